// Harmonic functions (paper eq. 1) against analytic solutions; one factorization for many right-hand
// sides; Bi-CGSTAB (the paper's solver) agrees with CHOLMOD; the periodic problem on the torus gives τ.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/param/harmonic.h"
#include "core/param/integrate.h"
#include "core/pointcloud/shapes.h"
#include "tests/param/analytic.h"

using namespace ps;
using namespace ps::param;
namespace shapes = ps::pointcloud::shapes;

namespace {
// Dirichlet on the two short sides of a W × H plate: f = 0 at x = -W/2, 1 at x = W/2.
struct PlateProblem {
  pointcloud::Cloud c = shapes::plate(2, 1, {3000, 11});
  std::vector<int> fixed;
  Eigen::VectorXd values;
  PlateProblem() {
    std::vector<double> v;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double x = c.position(i).x();
      if (std::abs(std::abs(x) - 1) < 1e-9) {
        fixed.push_back(int(i));
        v.push_back(x > 0 ? 1 : 0);
      }
    }
    values = Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  }
  double max_error(const Eigen::VectorXd& f) const {
    double e = 0;
    for (std::size_t i = 0; i < c.size(); ++i) e = std::max(e, std::abs(f[Eigen::Index(i)] - (c.position(i).x() + 1) / 2));
    return e;
  }
};
}  // namespace

TEST(ParamHarmonic, PlateDirichletIsLinear) {
  PlateProblem p;
  ASSERT_GT(p.fixed.size(), 40u);
  const Laplacian lap = robust_laplacian(p.c);
  HarmonicSolver s(lap, p.fixed);
  EXPECT_TRUE(s.pinned().empty());
  // The straight Neumann edges carry points exactly on them: the cotan solution is linear except next to
  // the four corners, where the fans are incomplete; measured 3.2e-3 there, 1.2e-3 elsewhere.
  EXPECT_LT(p.max_error(s.solve(p.values)), 5e-3);
}

TEST(ParamHarmonic, OneFactorizationManyRightHandSides) {
  PlateProblem p;
  const Laplacian lap = robust_laplacian(p.c);
  HarmonicSolver s(lap, p.fixed);
  Eigen::MatrixXd vals(p.values.size(), 2);
  vals.col(0) = p.values;
  vals.col(1) = 3 * p.values - Eigen::VectorXd::Ones(p.values.size());
  const Eigen::MatrixXd f = s.solve_many(vals, Eigen::MatrixXd());
  EXPECT_LT((f.col(1) - (3 * f.col(0) - Eigen::VectorXd::Ones(f.rows()))).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ParamHarmonic, BicgstabAgreesWithCholmod) {
  PlateProblem p;
  const Laplacian lap = umbrella_laplacian(p.c, 12);
  HarmonicSolver direct(lap, p.fixed);
  HarmonicOptions o;
  o.solver = "bicgstab";
  o.tolerance = 1e-12;
  HarmonicSolver iterative(lap, p.fixed, o);
  const Eigen::VectorXd a = direct.solve(p.values), b = iterative.solve(p.values);
  EXPECT_GT(iterative.last_iterations(), 10);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(ParamHarmonic, CylinderBetweenItsBoundaryLoops) {
  const double R = 1, L = 3;
  auto c = shapes::cylinder(R, L, {4000, 2});
  // The generator samples the two end circles exactly; fix those points (boundary detection is tested
  // with the point-cloud stage).
  std::vector<int> fixed;
  std::vector<double> v;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (std::abs(std::abs(c.position(i).z()) - L / 2) < 1e-9) {
      fixed.push_back(int(i));
      v.push_back(c.position(i).z() > 0 ? 1 : 0);
    }
  ASSERT_GT(fixed.size(), 100u);
  const Laplacian lap = robust_laplacian(c);
  HarmonicSolver s(lap, fixed);
  const Eigen::VectorXd f = s.solve(Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size())));
  double e = 0;
  for (std::size_t i = 0; i < c.size(); ++i) e = std::max(e, std::abs(f[Eigen::Index(i)] - (c.position(i).z() / L + 0.5)));
  EXPECT_LT(e, 5e-3);
  // Its Dirichlet energy is the conformal modulus 2πR/L of the annulus.
  EXPECT_NEAR(dirichlet_energy(lap, f) / (2 * M_PI * R / L), 1.0, 0.01);
}

TEST(ParamHarmonic, PeriodicOnTheTorusGivesTheModulus) {
  const double R = 2, r = 1, tau = r / std::sqrt(R * R - r * r);
  auto c = shapes::torus(R, r, {8000, 3});
  const Cut cut = analytic::meridian_cut(c, 0.6);
  const Laplacian lap = robust_laplacian(c);
  HarmonicSolver s(lap, {});
  EXPECT_EQ(s.pinned().size(), 1u);
  const Eigen::VectorXd f = s.solve_periodic(cut);
  const EdgeJumps J = jumps_from_cut(lap, cut);
  // Energy of the unit-period function around the axis = τ (docs/param.md). Measured (docs/param.md):
  // +0.06 % at 5000 points, -0.01 % at 10,000, +0.014 % at 20,000; the bound leaves a 5x margin.
  EXPECT_NEAR(dirichlet_energy(lap, f, &J) / tau, 1.0, 0.003);
  // And f is 1 - u/2π up to a constant.
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < c.size(); ++i) {
    double u = std::atan2(c.position(i).y(), c.position(i).x());
    if (u < 0) u += 2 * M_PI;
    const double d = f[Eigen::Index(i)] - (1 - u / (2 * M_PI));
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_LT(hi - lo, 5e-3);  // measured 2.5e-3
}

// A second solver on the same operator and fixed set reuses the first one's CHOLMOD factor (the homology
// basis and the torus map both pin one point of the same L) and solves identically; a changed copy of L
// or another fixed set gets a factorization of its own.
TEST(ParamHarmonic, FactorIsReusedOnlyForTheSameOperatorAndFixedSet) {
  const pointcloud::Cloud c = shapes::torus(2, 1, {3000, 5});
  const Laplacian lap = robust_laplacian(c);
  const Cut cut = analytic::meridian_cut(c, 0.6);
  HarmonicSolver first(lap, {});
  EXPECT_FALSE(first.reused_factor());
  const Eigen::VectorXd f1 = first.solve_periodic(cut);
  HarmonicSolver second(lap, {});
  EXPECT_TRUE(second.reused_factor());
  EXPECT_EQ(second.pinned(), first.pinned());
  EXPECT_EQ((second.solve_periodic(cut) - f1).norm(), 0.0);
  Laplacian scaled = lap;  // shares the cache pointer, not the matrix
  scaled.L *= 2;
  HarmonicSolver third(scaled, {});
  EXPECT_FALSE(third.reused_factor());
  EXPECT_LT((third.solve_periodic(cut) - f1).cwiseAbs().maxCoeff(), 1e-9);  // jump rhs scales with L
  HarmonicSolver fixed(lap, {0, 1});
  EXPECT_FALSE(fixed.reused_factor());
  EXPECT_TRUE(fixed.pinned().empty());
  HarmonicSolver iterative(lap, {}, HarmonicOptions{"bicgstab"});
  EXPECT_FALSE(iterative.reused_factor());
}

TEST(ParamHarmonic, RejectsBadFixedSets) {
  auto c = shapes::plate(1, 1, {300, 1});
  const Laplacian lap = umbrella_laplacian(c, 12);
  EXPECT_THROW(HarmonicSolver(lap, {0, 0}), ps::Error);
  EXPECT_THROW(HarmonicSolver(lap, {-1}), ps::Error);
  HarmonicSolver s(lap, {0, 1});
  EXPECT_THROW(s.solve(Eigen::VectorXd::Zero(3)), ps::Error);
}
