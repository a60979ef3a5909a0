// Geometric nonlinearity (docs/shell.md "Shell statics (geometrically nonlinear)", Sze, Liu & Lo 2004):
// a cantilever strip rolled up by an end moment (analytic tip position) and a cantilever under end shear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/common/log.h"
#include "core/shell/shell.h"
#include "tests/shell/analytic_param.h"
#include "tests/shell/shell_options.h"

using namespace ps;
using namespace ps::shell;

namespace {

struct Strip {
  ps::shell::testing::AnalyticShape shape;
  std::vector<int> root, tip;
  int tip_mid = -1;
};

Strip strip(double length, int points) {
  Strip s{ps::shell::testing::plate(length, 1.0, points), {}, {}, -1};
  double best = 1e9;
  for (std::size_t i = 0; i < s.shape.cloud->size(); ++i) {
    const Vec3& x = s.shape.cloud->position(i);
    if (std::abs(x.x() + length / 2) < 1e-9) s.root.push_back(int(i));
    if (std::abs(x.x() - length / 2) < 1e-9) s.tip.push_back(int(i));
    const double d = (x - Vec3(length / 2, 0, 0)).norm();
    if (d < best) best = d, s.tip_mid = int(i);
  }
  return s;
}

ShellOptions strip_options(int nodes) {
  return ps::shell::testing::kl_options(1.2e6, 0.0, 0.1, nodes, Basis::cubic, 4, /*nonlinear=*/true);
}

int env_int(const char* name, int fallback) { return std::getenv(name) ? std::atoi(std::getenv(name)) : fallback; }

}  // namespace

namespace {

// Rolls the strip up by M = ratio · M_max in `steps` load steps and checks the tip against the analytic
// circle arc within 1 % of L. PS_ROLL_NODES / PS_ROLL_POINTS / PS_NOLS / PS_VERBOSE for experiments.
void roll_up(double ratio, int steps) {
  const double L = 12, EI = 100, Mmax = 2 * M_PI * EI / L;
  if (std::getenv("PS_VERBOSE")) ps::log::set_level(ps::log::Level::verbose);
  Strip st = strip(L, env_int("PS_ROLL_POINTS", 1500));
  Shell s(*st.shape.cloud, st.shape.param, strip_options(env_int("PS_ROLL_NODES", 160)));
  s.clamp(st.root);
  // About −y: the tip curls up toward +z.
  s.moment(st.tip, [&](double) { return Vec3(0, -ratio * Mmax, 0); });
  const StaticResult r = s.solve_static({steps, 1e-8, 30, std::getenv("PS_NOLS") == nullptr});
  const double phi = ratio * Mmax * L / EI;
  const double u_ref = -(L - (L / phi) * std::sin(phi)), w_ref = (L / phi) * (1 - std::cos(phi));
  const Vec3 d = s.displacement(st.tip_mid);
  std::printf("roll-up M/Mmax %.2f: nodes %d u %.4f (ref %.4f) w %.4f (ref %.4f) iterations %d %.1f s\n", ratio,
              s.info().nodes, d.x(), u_ref, d.z(), w_ref, r.iterations, r.seconds);
  EXPECT_NEAR(d.x(), u_ref, 1e-2 * L);
  EXPECT_NEAR(d.z(), w_ref, 1e-2 * L);
}

}  // namespace

TEST(ShellNonlinear, CantileverRolledUpByEndMoment) {
  roll_up(env_int("PS_ROLL_PERCENT", 25) / 100.0, env_int("PS_ROLL_STEPS", 5));
}

// Half and full roll-up (docs/shell.md: M/M_max = 0.5 and 1.0, a closed circle), at the same load increment
// per step (0.05 M_max; 0.1 fails to converge in the first step). 160 nodes: measured 0.5 → tip (−12.01, 7.63),
// 1.0 → (−11.971, −0.001), 207 Newton iterations, 10.8 s user on one core.
TEST(ShellNonlinear, CantileverRolledUpHalfWay) { roll_up(0.5, 10); }
TEST(ShellNonlinear, CantileverRolledIntoACircle) { roll_up(1.0, 20); }

TEST(ShellNonlinear, LoadTangentsMatchFiniteDifferences) {
  // Edge couple and follower pressure: ∂f_ext/∂u against central differences at a deformed state.
  Strip st = strip(4.0, 600);
  Shell s(*st.shape.cloud, st.shape.param, strip_options(60));
  s.moment(st.tip, [](double) { return Vec3(0, -3.0, 0); });
  s.pressure([](double) { return 2.0; });
  const Assembler& as = s.assembler();
  Eigen::VectorXd u(as.dofs());
  for (int i = 0; i < u.size(); ++i) u[i] = 0.05 * std::sin(0.7 * i + 0.3);
  const LoadEvaluation f = s.loads().evaluate(as, u, 0, true);
  ASSERT_TRUE(f.has_tangent);
  const Eigen::MatrixXd T = Eigen::MatrixXd(f.tangent);
  const double h = 1e-6;
  double err = 0;
  for (int j = 0; j < u.size(); ++j) {
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    const Eigen::VectorXd col = (s.loads().evaluate(as, up, 0, false).force - s.loads().evaluate(as, um, 0, false).force) / (2 * h);
    err = std::max(err, (col - T.col(j)).norm());
  }
  EXPECT_LT(err, 1e-6 * T.norm());
  EXPECT_GT(T.norm(), 0);
}

TEST(ShellNonlinear, CantileverUnderEndShear) {
  // Sze et al. §3.1: L = 10, width 1, h = 0.1, E = 1.2e6, ν = 0, P_max = 4 (dead load on the tip edge).
  const double L = 10, Pmax = 4;
  Strip st = strip(L, env_int("PS_SHEAR_POINTS", 1300));
  Shell s(*st.shape.cloud, st.shape.param, strip_options(env_int("PS_SHEAR_NODES", 140)));
  s.clamp(st.root);
  s.force(st.tip, [&](double) { return Vec3(0, 0, Pmax); });
  const StaticResult r = s.solve_static({env_int("PS_SHEAR_STEPS", 6), 1e-8, 30, true});
  const Vec3 d = s.displacement(st.tip_mid);
  std::printf("end shear P = Pmax: nodes %d -u %.4f (ref 3.286) w %.4f (ref 6.698) iterations %d %.1f s\n",
              s.info().nodes, -d.x(), d.z(), r.iterations, r.seconds);
  EXPECT_NEAR(-d.x(), 3.286, 1e-2 * 3.286);
  EXPECT_NEAR(d.z(), 6.698, 1e-2 * 6.698);
}
