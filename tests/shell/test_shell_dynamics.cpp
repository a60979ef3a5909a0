// Mass and stiffness together (docs/shell.md "Dynamics"): natural frequencies of a simply supported
// plate, energy conservation of undamped Newmark, monotone decay under backward Euler, one factorization
// for a linear model with a fixed step, and divergence reported as an error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/shell/shell.h"
#include "tests/shell/analytic_param.h"
#include "tests/shell/shell_options.h"

using namespace ps;
using namespace ps::shell;

namespace {

struct Plate {
  ps::shell::testing::AnalyticShape shape;
  std::vector<int> edge;
  int centre = -1;
};

Plate plate(int points) {
  Plate p{ps::shell::testing::plate(1.0, 1.0, points), {}, -1};
  p.edge = ps::shell::testing::plate_edge(*p.shape.cloud, 1.0, 1.0);
  double best = 1e9;
  for (std::size_t i = 0; i < p.shape.cloud->size(); ++i) {
    const Vec3& x = p.shape.cloud->position(i);
    if (x.norm() < best) best = x.norm(), p.centre = int(i);
  }
  return p;
}

ShellOptions options(int nodes, int quadrature) {
  ShellOptions o = ps::shell::testing::kl_options(1e7, 0.3, 0.01, nodes, Basis::cubic, quadrature);
  o.material.density = 1000;
  return o;
}

}  // namespace

TEST(ShellDynamics, SimplySupportedPlateFirstSixFrequencies) {
  Plate p = plate(3000);
  Shell s(*p.shape.cloud, p.shape.param, options(400, 5));
  s.fix(p.edge, "xyz");
  const ModesResult m = s.modes(6);
  const Material& mat = s.options().material;
  const double scale = std::sqrt(mat.density * mat.thickness / mat.bending_stiffness());  // a = 1
  const double ref[6] = {19.739, 49.348, 49.348, 78.957, 98.696, 98.696};
  ASSERT_EQ(m.omega.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const double lam = m.omega[std::size_t(k)] * scale;
    std::printf("mode %d: lambda %.4f reference %.3f error %.3f %%\n", k + 1, lam, ref[k], 100 * (lam / ref[k] - 1));
    EXPECT_NEAR(lam, ref[k], 1e-2 * ref[k]);
    EXPECT_NEAR(m.frequency[std::size_t(k)], m.omega[std::size_t(k)] / (2 * M_PI), 1e-12);
  }
}

namespace {

// Pressure for ten steps, then free vibration; returns the total energy at every step after release.
// The plate's first frequency is f1 = 19.74 √(D/ρh) / 2π ≈ 0.95 Hz (period ≈ 1.05).
std::vector<double> free_vibration(Integrator integ, double dt, int steps, int* factorizations) {
  Plate p = plate(1200);
  Shell s(*p.shape.cloud, p.shape.param, options(144, 4));
  s.fix(p.edge, "xyz");
  const double release = 10.5 * dt;
  s.pressure([release](double t) { return t < release ? -10.0 : 0.0; });
  s.run({dt, 10, integ});
  std::vector<double> e;
  const RunReport r = s.run({dt, steps, integ}, [&](int, double) {
    const Energies en = s.energy();
    e.push_back(en.kinetic + en.membrane + en.bending);
    return true;
  });
  *factorizations = r.factorizations;
  EXPECT_GT(std::abs(s.displacement(p.centre).z()) + e.back(), 0);
  return e;
}

}  // namespace

TEST(ShellDynamics, NewmarkConservesEnergyOver1000Steps) {
  int fac = -1;
  const std::vector<double> e = free_vibration(Integrator::newmark, 0.01, 1000, &fac);  // ~10 periods
  double lo = e.front(), hi = e.front();
  for (double v : e) lo = std::min(lo, v), hi = std::max(hi, v);
  std::printf("Newmark: energy %.6g, drift (max - min)/E0 = %.3g over %zu steps\n", e.front(), (hi - lo) / e.front(), e.size());
  EXPECT_GT(e.front(), 0);
  EXPECT_LT((hi - lo) / e.front(), 1e-3);
  EXPECT_EQ(fac, 0);  // linear model, same dt as the first run: the factorization is reused
}

TEST(ShellDynamics, BackwardEulerDecaysMonotonically) {
  int fac = -1;
  const std::vector<double> e = free_vibration(Integrator::backward_euler, 0.02, 200, &fac);
  for (std::size_t k = 1; k < e.size(); ++k) EXPECT_LE(e[k], e[k - 1] * (1 + 1e-12)) << "step " << k;
  EXPECT_LT(e.back(), 0.5 * e.front());  // numerical damping does remove energy
  EXPECT_EQ(fac, 0);
}

TEST(ShellDynamics, LinearFixedStepFactorsOnce) {
  Plate p = plate(800);
  Shell s(*p.shape.cloud, p.shape.param, options(100, 3));
  s.fix(p.edge, "xyz");
  s.gravity([](double) { return Vec3(0, 0, -9.81); });
  const RunReport a = s.run({1e-3, 20, Integrator::newmark});
  EXPECT_EQ(a.factorizations, 1);
  const RunReport b = s.run({1e-3, 20, Integrator::newmark});
  EXPECT_EQ(b.factorizations, 0);
  const RunReport c = s.run({2e-3, 5, Integrator::newmark});
  EXPECT_EQ(c.factorizations, 1);  // a new dt needs a new matrix
  EXPECT_NEAR(s.time(), 0.05, 1e-12);
}

TEST(ShellDynamics, DivergenceIsAnErrorNamingTheStep) {
  Plate p = plate(800);
  ShellOptions o = options(100, 3);
  Shell s(*p.shape.cloud, p.shape.param, o);
  s.fix(p.edge, "xyz");
  s.force({p.centre}, [](double t) { return t > 0.0025 ? Vec3(0, 0, NAN) : Vec3(0, 0, -1); });
  try {
    s.run({1e-3, 10, Integrator::backward_euler});
    FAIL() << "expected an error";
  } catch (const ps::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t = 0.003"), std::string::npos) << msg;
  }
  EXPECT_NEAR(s.time(), 0.002, 1e-12);  // the last good state is kept
}
