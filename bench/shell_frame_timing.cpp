// Frame-time benchmark: a cantilevered aluminium plate (the default scenario's
// model: 1 m × 0.5 m, E = 7e10, t = 2 mm, clamped along x = −0.5, 2 N at the free corners ramped over
// 0.1 s, backward Euler dt = 0.005) at ~500 nodes, linear (matrix factored once) and geometrically
// nonlinear (Newton with reassembly). Prints per-frame CPU time (getrusage: the process's user + system
// time, so a loaded machine inflates it less than wall time) and the split between assembly,
// factorization and solve.
//
//   build/tests/bench/shell_frame_timing [nodes=500] [linear frames=200] [nonlinear frames=20]
//
// Single-threaded: nothing in ps_shell spawns threads (Eigen without OpenMP, CHOLMOD without TBB/OpenMP
// for these sizes); run it with `taskset -c 0` to pin it to one core.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/common/huge_pages.h"
#include "core/common/log.h"
#include "core/shell/shell.h"
#include "tests/shell/cantilever_plate.h"

using namespace ps;
using namespace ps::shell;

namespace {

double cpu_seconds() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) + 1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

struct Case {
  const char* name;
  Basis basis;
  double eta;
  KktSolver kkt;
  bool reuse_tangent = false;
};

void run_case(const testing::CantileverPlate& model, const Case& c, int nodes, bool nonlinear, int frames) {
  const testing::AnalyticShape& plate = model.shape;
  ShellOptions o = model.options(nonlinear, nodes);
  o.kkt = c.kkt;
  o.reuse_tangent = c.reuse_tangent;
  o.discretization.basis = c.basis;
  o.discretization.eta = c.eta;
  Shell s(*plate.cloud, plate.param, o);
  model.load(s);
  const ShellInfo info = s.info();
  const double dt = 0.005;
  // First frame: setup (assembler, mass, constraint reduction) and, for the linear model, the one factorization.
  const double c0 = cpu_seconds();
  const StepReport first = s.step(dt);
  const double setup = cpu_seconds() - c0;
  double assembly = 0, factor = 0, solve = 0, assembly_cpu = 0, factor_cpu = 0, solve_cpu = 0;
  int iterations = 0, refactors = 0;
  const double c1 = cpu_seconds();
  for (int k = 0; k < frames; ++k) {
    const StepReport r = s.step(dt);
    assembly += r.assembly_seconds;
    factor += r.factor_seconds;
    solve += r.solve_seconds;
    assembly_cpu += r.assembly_cpu;
    factor_cpu += r.factor_cpu;
    solve_cpu += r.solve_cpu;
    iterations += r.iterations;
    refactors += r.refactored ? 1 : 0;
  }
  const double per = (cpu_seconds() - c1) / frames;
  const int tip = model.tip;
  std::printf("%-9s %-27s nodes %4d  dofs %5d  constraints %3d  q-points %5d  nodes/q %4.1f\n",
              nonlinear ? "nonlinear" : "linear", c.name, info.nodes, info.dofs, s.info().independent_constraints,
              info.quadrature_points, info.mean_active_nodes);
  std::printf("          first frame %.1f ms CPU (factorization %.1f ms CPU)\n", 1e3 * setup, 1e3 * first.factor_cpu);
  std::printf("          frame %.3f ms CPU = assembly %.3f + factorization %.3f + solve %.3f + rest %.3f ms CPU;"
              " %.2f Newton its, %d of %d frames refactored\n",
              1e3 * per, 1e3 * assembly_cpu / frames, 1e3 * factor_cpu / frames, 1e3 * solve_cpu / frames,
              1e3 * (per - (assembly_cpu + factor_cpu + solve_cpu) / frames), double(iterations) / frames, refactors,
              frames);
  if (nonlinear) {
    // Per-quadrature-point cost of the two assembly orders at the final state (CPU, 5 repetitions each).
    const Assembler& as = s.assembler();
    AssemblyResult ar;
    double per_order[3] = {0, 0, 0};
    for (int order = 1; order <= 2; ++order) {
      as.assemble_into(s.nodal_displacements(), order, ar);
      const double a0 = cpu_seconds();
      for (int k = 0; k < 5; ++k) as.assemble_into(s.nodal_displacements(), order, ar);
      per_order[order] = (cpu_seconds() - a0) / 5;
    }
    std::printf("          assembly per quadrature point: forces %.2f us, forces + stiffness %.2f us CPU"
                " (%.1f / %.1f ms per assembly)\n",
                1e6 * per_order[1] / info.quadrature_points, 1e6 * per_order[2] / info.quadrature_points,
                1e3 * per_order[1], 1e3 * per_order[2]);
  }
  std::printf("          tip deflection %.6e m at t = %.3f\n", -s.displacement(tip).z(), s.time());
}

}  // namespace

int main(int argc, char** argv) {
  // As the pointshell program does (core/common/huge_pages.h): on these VMs a fresh 4 KiB page costs 10–40 µs,
  // and the per-factorization buffers (the reduced matrix, CHOLMOD's transpose workspace) would pay it.
  ps::enable_huge_pages(argv);
  const int nodes = argc > 1 ? std::atoi(argv[1]) : 500;
  const int linear_frames = argc > 2 ? std::atoi(argv[2]) : 200;
  const int nonlinear_frames = argc > 3 ? std::atoi(argv[3]) : 20;
  const std::string only = std::getenv("PS_FRAME_CASE") ? std::getenv("PS_FRAME_CASE") : "";
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  log::set_level(std::getenv("PS_VERBOSE") ? log::Level::verbose : log::Level::quiet);
  const testing::CantileverPlate plate(3000);
  const Case cases[] = {
      {"cubic eta 5.5 KKT (LU)", Basis::cubic, 5.5, KktSolver::lu},
      {"cubic eta 5.5 elimination", Basis::cubic, 5.5, KktSolver::elimination},
      {"cubic eta 4.5 elimination", Basis::cubic, 4.5, KktSolver::elimination},
      {"quadratic eta 4.5 elimin.", Basis::quadratic, 4.5, KktSolver::elimination},
      {"cubic eta 5.5 elim+reuse", Basis::cubic, 5.5, KktSolver::elimination, true},
      {"quadratic eta 4.5 el+reuse", Basis::quadratic, 4.5, KktSolver::elimination, true},
  };
  for (const Case& c : cases) {
    if (!only.empty() && std::string(c.name).find(only) == std::string::npos) continue;
    if (c.reuse_tangent) continue;  // a nonlinear option
    try {
      run_case(plate, c, nodes, false, linear_frames);
    } catch (const std::exception& e) {
      std::printf("linear    %-26s FAILED: %s\n", c.name, e.what());
    }
  }
  for (const Case& c : cases) {
    if (!only.empty() && std::string(c.name).find(only) == std::string::npos) continue;
    try {
      run_case(plate, c, nodes, true, nonlinear_frames);
    } catch (const std::exception& e) {
      std::printf("nonlinear %-26s FAILED: %s\n", c.name, e.what());
    }
  }
  return 0;
}
