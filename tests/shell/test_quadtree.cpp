// The λ-driven, 2:1 balanced quadtree (core/shell/quadtree.h) and the Gauss cells (quadrature.h).
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/shell/quadrature.h"
#include "core/shell/quadtree.h"
#include "tests/shell/analytic_param.h"

namespace ps::shell {
namespace {

Quadtree build(const param::Parameterization& p, int target, double spacing = 0) {
  QuadtreeOptions o;
  o.target_nodes = target;
  o.spacing = spacing;
  return Quadtree::build(p, o);
}

double leaf_area(const Quadtree& t, int patch) {
  double a = 0;
  for (int c : t.leaves())
    if (t.cell(c).patch == patch) a += t.cell(c).size.prod();
  return a;
}

TEST(GaussLegendre, ExactForDegree2nMinus1) {
  for (int n = 1; n <= 6; ++n) {
    const GaussRule r = gauss_legendre(n);
    for (int d = 0; d <= 2 * n - 1; ++d) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += r.w[std::size_t(k)] * std::pow(r.x[std::size_t(k)], d);
      const double exact = d % 2 ? 0.0 : 2.0 / (d + 1);
      EXPECT_NEAR(s, exact, 1e-14) << "n=" << n << " degree " << d;
    }
    // ... and not for 2n (the rule is what it claims, not a higher one).
    double s = 0;
    for (int k = 0; k < n; ++k) s += r.w[std::size_t(k)] * std::pow(r.x[std::size_t(k)], 2 * n);
    EXPECT_GT(std::abs(s - 2.0 / (2 * n + 1)), 1e-6);
  }
  EXPECT_THROW(gauss_legendre(0), Error);
}

TEST(Quadtree, LeavesTileThePatchAndQuadratureIntegratesArea) {
  auto s = testing::cylindrical_panel(25, 50, 80, 3000);
  const Quadtree t = build(s.param, 200);
  const Eigen::AlignedBox2d box = s.param.patches[0].domain;
  EXPECT_NEAR(leaf_area(t, 0), box.volume(), 1e-9 * box.volume());
  double w = 0, wx = 0;
  for (const CellPoint& q : leaf_quadrature(t, 3)) {
    w += q.weight;
    wx += q.weight * q.theta.x() * q.theta.x() * q.theta.y() * q.theta.y();
    EXPECT_EQ(t.locate(0, q.theta), q.cell);
  }
  EXPECT_NEAR(w, box.volume(), 1e-9 * box.volume());
  // ∫ x² y² over the rectangle, exact for 3-point Gauss on every cell.
  const double a = box.max().x(), b = box.max().y();
  const double exact = (2 * a * a * a / 3) * (2 * b * b * b / 3);
  EXPECT_NEAR(wx, exact, 1e-9 * exact);
}

TEST(Quadtree, TargetNodeCountIsMet) {
  auto plate = testing::plate(1, 1, 2000);
  auto cyl = testing::open_cylinder(1, 3, 4000);
  for (int target : {100, 500, 2000}) {
    const int n1 = build(plate.param, target).leaf_count();
    const int n2 = build(cyl.param, target).leaf_count();
    EXPECT_NEAR(n1, target, 0.1 * target) << "plate";
    EXPECT_NEAR(n2, target, 0.1 * target) << "cylinder";
  }
}

// Uniform λ (isometric panel): one level everywhere, square cells of side ≤ h on the surface.
TEST(Quadtree, UniformLambdaGivesUniformCells) {
  auto s = testing::cylindrical_panel(2, 3, 90, 3000);
  const Quadtree t = build(s.param, 0, 0.2);
  EXPECT_DOUBLE_EQ(t.spacing(), 0.2);
  for (int c : t.leaves()) {
    EXPECT_EQ(t.cell(c).level, 0);
    EXPECT_LE(t.cell(c).size.maxCoeff(), 0.2 + 1e-12);
    EXPECT_GT(t.cell(c).size.minCoeff(), 0.1);
    EXPECT_LT(t.cell(c).size.maxCoeff() / t.cell(c).size.minCoeff(), 1.2);
  }
}

// λ = e^θ1 (exponential map): cells shrink where λ grows, so that λ·l stays in (h/2, h] (before the
// balance refines some more) and the surface density of nodes is about uniform.
TEST(Quadtree, LambdaDrivesTheDepth) {
  auto s = testing::exp_sector(2.0, 1.0, 6000);
  QuadtreeOptions o;
  o.spacing = 0.25;
  o.balance = false;
  const Quadtree raw = Quadtree::build(s.param, o);
  int deepest = 0;
  for (int c : raw.leaves()) {
    const Cell& cell = raw.cell(c);
    const double lambda_hi = std::exp(cell.lo.x() + cell.size.x());
    EXPECT_LE(lambda_hi * cell.size.maxCoeff(), 0.25 * (1 + 1e-6) * std::exp(0.2)) << "cell too big on the surface";
    if (cell.level > 0) {
      // its parent was too big: λ·(2l) > h with λ the largest in the parent.
      const double parent_lambda = std::exp(cell.lo.x() + 2 * cell.size.x());
      EXPECT_GT(parent_lambda * 2 * cell.size.maxCoeff(), 0.25 * std::exp(-0.2));
    }
    deepest = std::max(deepest, cell.level);
  }
  EXPECT_GE(deepest, 2);   // λ ranges over e² ≈ 7.4: at least two levels
  // Node density on the surface (leaves per surface area) in the inner and outer halves of θ1.
  const Quadtree t = build(s.param, 0, 0.25);
  double inner = 0, outer = 0;
  for (int c : t.leaves()) (t.cell(c).center().x() < 1.0 ? inner : outer) += 1;
  const double area_inner = 0.5 * (std::exp(2.0) - 1) * 1.0, area_outer = 0.5 * (std::exp(4.0) - std::exp(2.0)) * 1.0;
  const double ratio = (outer / area_outer) / (inner / area_inner);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
  // Without λ the parameter-plane density would differ by the area ratio e² ≈ 7.4.
  EXPECT_GT(outer / inner, 4.0);
}

TEST(Quadtree, TwoToOneBalanceAfterBuildAndSplits) {
  auto s = testing::exp_sector(2.5, 1.0, 6000);
  Quadtree t = build(s.param, 300);
  EXPECT_TRUE(t.balanced());
  // Split the corner leaf six times: the refinement must ripple outward to keep 2:1.
  for (int k = 0; k < 6; ++k) {
    const int leaf = t.locate(0, Vec2(1e-9, 1e-9));
    const std::vector<int> split = t.split(leaf);
    EXPECT_GE(split.size(), 1u);
    EXPECT_TRUE(t.balanced());
  }
  EXPECT_GE(t.cell(t.locate(0, Vec2(1e-9, 1e-9))).level, 6);
  // A tree that is not balanced is detected (the check can fail): a λ spike at one point of a plate
  // refines a single corner deeply.
  auto plate = testing::plate(1, 1, 2000);
  plate.param.lambda[std::size_t(plate.cloud->nearest(Vec3(0.5, 0.5, 0)))] = 64;
  QuadtreeOptions o;
  o.spacing = 0.2;
  o.balance = false;
  Quadtree raw = Quadtree::build(plate.param, o);
  EXPECT_GE(raw.max_depth(), 4);
  EXPECT_FALSE(raw.balanced());
  const int before = raw.leaf_count();
  raw.balance();
  EXPECT_TRUE(raw.balanced());
  EXPECT_GT(raw.leaf_count(), before);
}

// Balance reaches across the periodic seam of the cylinder: refining at θ1 = max refines θ1 = 0.
TEST(Quadtree, BalanceCrossesSeams) {
  auto s = testing::open_cylinder(1, 2, 3000);
  Quadtree t = build(s.param, 0, 0.3);
  const double period = s.param.patches[0].domain.max().x();
  for (int k = 0; k < 3; ++k) t.split(t.locate(0, Vec2(period - 1e-9, 0.05)));
  EXPECT_TRUE(t.balanced());
  const int other = t.locate(0, Vec2(1e-9, 0.05));
  EXPECT_GE(t.cell(other).level, 2) << "the leaf across the seam was not refined";
  // Its edge neighbours include leaves on the other side of the seam.
  bool across = false;
  for (int n : t.edge_neighbours(other))
    if (t.cell(n).center().x() > period / 2) across = true;
  EXPECT_TRUE(across);
}

// Local refinement around a point (a point load): cells there reach the requested size, the tree stays
// balanced, and far cells are untouched.
TEST(Quadtree, RefineAroundAPoint) {
  auto s = testing::open_cylinder(1, 2, 3000);
  Quadtree t = build(s.param, 0, 0.25);
  const int before = t.leaf_count();
  const Vec2 load(3.0, 0.0);
  EXPECT_GT(t.refine_around(0, load, 0.1, 0.25 / 8), 0);
  EXPECT_TRUE(t.balanced());
  EXPECT_LE(t.cell(t.locate(0, load)).size.maxCoeff(), 0.25 / 8 + 1e-12);
  EXPECT_LE(t.cell(t.locate(0, load + Vec2(0.09, -0.09))).size.maxCoeff(), 0.25 / 8 + 1e-12);
  EXPECT_EQ(t.cell(t.locate(0, Vec2(0.2, 0.8))).level, 0);   // far away
  EXPECT_GT(t.leaf_count(), before + 30);
  EXPECT_EQ(t.refine_around(0, load, 0.1, 0.25 / 8), 0);   // already fine enough
  EXPECT_THROW(t.refine_around(2, load, 0.1, 0.1), Error);
}

// A load next to the periodic seam of a cylinder refines both sides of the seam alike (the square around it
// is carried through the seam map): before, the far side of θ1 = 0 ≡ 2π stayed coarse.
TEST(Quadtree, RefineAroundAPointReachesAcrossASeam) {
  auto s = testing::open_cylinder(1, 2, 3000);
  Quadtree t = build(s.param, 0, 0.25);
  const Vec2 load(0.05, 0.0);
  EXPECT_GT(t.refine_around(0, load, 0.1, 0.25 / 8), 0);
  EXPECT_TRUE(t.balanced());
  EXPECT_LE(t.cell(t.locate(0, load)).size.maxCoeff(), 0.25 / 8 + 1e-12);
  EXPECT_LE(t.cell(t.locate(0, Vec2(2 * M_PI - 0.04, 0.05))).size.maxCoeff(), 0.25 / 8 + 1e-12);  // across
  EXPECT_EQ(t.cell(t.locate(0, Vec2(M_PI, 0.0))).level, 0);  // far away
}

TEST(Quadtree, BadInputIsAClearError) {
  auto s = testing::plate(1, 1, 500);
  param::Parameterization p = s.param;
  p.lambda.pop_back();
  try {
    build(p, 100);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("conformal factors"), std::string::npos) << e.what();
  }
  p = s.param;
  p.lambda[3] = -1;
  EXPECT_THROW(build(p, 100), Error);
  p = s.param;
  p.patch[0] = 4;
  EXPECT_THROW(build(p, 100), Error);
  EXPECT_THROW(build(s.param, 0), Error);
  Quadtree t = build(s.param, 50);
  EXPECT_THROW(t.split(-1), Error);
  const int leaf = t.leaves()[0];
  t.split(leaf);
  EXPECT_THROW(t.split(leaf), Error);   // no longer a leaf
}

}  // namespace
}  // namespace ps::shell
