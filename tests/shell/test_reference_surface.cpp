// The reference surface fitted from the cloud (core/shell/reference_surface.h) and the discretization
// as a whole (discretization.h): exactness on a plane, convergence on a cylinder, the geometry the
// mechanics reads from it, the cloud points' interpolation data, and errors for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/pointcloud/cloud.h"

#include "core/common/error.h"
#include "core/shell/discretization.h"
#include "tests/shell/analytic_param.h"

namespace ps::shell {
namespace {

DiscretizationOptions options(int nodes, Basis basis = Basis::quadratic) {
  DiscretizationOptions o;
  o.target_nodes = nodes;
  o.basis = basis;
  return o;
}

TEST(ReferenceSurface, PlaneIsExact) {
  auto s = testing::plate(2, 1, 3000);
  const Discretization d = discretize(*s.cloud, s.param, options(200));
  EXPECT_LT(d.fit.rms, 1e-11);
  EXPECT_LT(d.fit.max, 1e-11);
  for (const QuadraturePoint& q : d.quadrature) {
    EXPECT_LT((d.reference_position(q.shape) - Vec3(q.theta.x(), q.theta.y(), 0)).norm(), 1e-11);
    EXPECT_LT((q.shape.combine(q.shape.N1, d.reference) - Vec3(1, 0, 0)).norm(), 1e-9);
    EXPECT_LT((q.shape.combine(q.shape.N2, d.reference) - Vec3(0, 1, 0)).norm(), 1e-9);
    EXPECT_LT(q.shape.combine(q.shape.N11, d.reference).norm(), 1e-7);
  }
  // Counts and bookkeeping.
  EXPECT_NEAR(d.node_count(), 200, 20);
  const int g = d.options.quadrature_order;  // Gauss points per cell side
  EXPECT_EQ(d.quadrature.size(), std::size_t(d.tree.leaf_count() * g * g));
  EXPECT_EQ(d.cloud_points.size(), s.cloud->size());
  EXPECT_DOUBLE_EQ(d.eta, default_eta(Basis::quadratic));
  double area = 0;
  for (const QuadraturePoint& q : d.quadrature) area += q.weight;
  EXPECT_NEAR(area, 2.0, 1e-12);
}

// Fit error and geometry on a cylinder (R = 1) as the nodes are refined: x̄ at the Gauss points vs the
// exact surface, the metric ā11 = |x̄,1|² (= λ² = 1) and the curvature b̄11 = x̄,11 · n (= −1/R).
struct CylinderErrors {
  double fit, position, metric, curvature;
};

CylinderErrors cylinder_errors(int nodes, Basis basis) {
  auto s = testing::open_cylinder(1, 2, 8000, 3);
  const Discretization d = discretize(*s.cloud, s.param, options(nodes, basis));
  CylinderErrors e{d.fit.rms, 0, 0, 0};
  for (const QuadraturePoint& q : d.quadrature) {
    const Vec3 x = d.reference_position(q.shape);
    const Vec3 a1 = q.shape.combine(q.shape.N1, d.reference), a2 = q.shape.combine(q.shape.N2, d.reference);
    const Vec3 n = a1.cross(a2).normalized();
    const Vec3 a11 = q.shape.combine(q.shape.N11, d.reference);
    e.position = std::max(e.position, (x - s.surface(q.patch, q.theta)).norm());
    e.metric = std::max(e.metric, std::abs(a1.squaredNorm() - 1));
    e.curvature = std::max(e.curvature, std::abs(std::abs(a11.dot(n)) - 1));
  }
  return e;
}

TEST(ReferenceSurface, CylinderFitConverges) {
  for (Basis basis : {Basis::quadratic, Basis::cubic}) {
    CylinderErrors prev{};
    const int steps = basis == Basis::quadratic ? 3 : 2;
    for (int k = 0; k < steps; ++k) {
      const int nodes = 50 << (2 * k);   // spacing halves at each step
      const CylinderErrors e = cylinder_errors(nodes, basis);
      std::printf("%s %4d nodes: fit rms %.3e, max |x̄ − x| at Gauss points %.3e, |ā11 − 1| %.3e, |b̄11 + 1| %.3e\n",
                  to_string(basis).c_str(), nodes, e.fit, e.position, e.metric, e.curvature);
      if (k > 0) {
        // Order ≥ 3 for positions (≈ h^(p+1)); at least 3× per halving for the curvature.
        EXPECT_LT(e.fit, prev.fit / 6) << to_string(basis);
        EXPECT_LT(e.position, prev.position / 6) << to_string(basis);
        EXPECT_LT(e.curvature, prev.curvature / 2.5) << to_string(basis);
      }
      prev = e;
    }
    // Measured (docs/shell.md): quadratic at 800 nodes 8e-6 / 2e-3 / 7e-3, cubic at 200 nodes 2e-5 / 6e-5 / 1.4e-2.
    EXPECT_LT(prev.position, 1e-4);
    EXPECT_LT(prev.metric, basis == Basis::quadratic ? 5e-3 : 2e-4);
    EXPECT_LT(prev.curvature, basis == Basis::quadratic ? 1.5e-2 : 3e-2);
  }
}

// The cloud points ride along: an affine motion of the nodes moves every cloud point the same way.
TEST(ReferenceSurface, CloudPointsInterpolateNodalMotion) {
  auto s = testing::cylindrical_panel(25, 50, 80, 4000);
  const Discretization d = discretize(*s.cloud, s.param, options(150));
  Eigen::Matrix3d A;
  A << 1.1, 0.2, 0, -0.1, 0.9, 0.3, 0.05, 0, 1.2;
  const Vec3 c(1, -2, 3);
  std::vector<Vec3> moved;
  for (const Vec3& X : d.reference) moved.push_back(A * X + c);
  double worst = 0;
  for (std::size_t p = 0; p < s.cloud->size(); ++p) {
    const Vec3 expect = A * d.cloud_points[p].interpolate(d.reference) + c;
    worst = std::max(worst, (d.cloud_points[p].interpolate(moved) - expect).norm());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(d.fit.relative_rms, 1e-4);
  // Selections: shape values and node sets of a few points.
  const std::vector<int> pick = {0, 7, 11};
  const std::vector<ShapeValues> v = d.at_points(pick);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[1].nodes, d.nodes_at_point(7));
  const std::vector<int> all = d.nodes_at_points(pick);
  for (int n : d.nodes_at_point(11)) EXPECT_TRUE(std::binary_search(all.begin(), all.end(), n));
  EXPECT_THROW(d.at_points({-1}), Error);
  // evaluate() anywhere equals the stored cloud-point values.
  const ShapeValues e = d.evaluate(s.param.patch[7], s.param.theta[7]);
  EXPECT_EQ(e.nodes, v[1].nodes);
  EXPECT_LT((e.N - v[1].N).norm(), 1e-14);
}

// A chart that does not fill its rectangle (the opened bunny's disk in its bounding rectangle): the points of
// a plate inside the disk of radius 0.5, the patch the whole square. The empty corners get no quadrature and
// no node beyond one ghost ring; the quadrature then integrates the disk, and the plane is still exact.
TEST(ReferenceSurface, ChartWithEmptyCornersIntegratesOnlyTheCloud) {
  auto full = testing::plate(1, 1, 8000);
  Points disk;
  for (const Vec3& x : full.cloud->positions())
    if (x.norm() <= 0.5) disk.push_back(x);
  auto s = testing::plate(1, 1, 8000);  // the same parameterization rebuilt on the disk's points
  s.param.theta.clear();
  s.param.patch.clear();
  s.param.lambda.clear();
  s.param.patches[0].points.clear();
  for (std::size_t i = 0; i < disk.size(); ++i) {
    s.param.theta.emplace_back(disk[i].x(), disk[i].y());
    s.param.patch.push_back(0);
    s.param.lambda.push_back(1.0);
    s.param.patches[0].points.push_back(int(i));
  }
  const pointcloud::Cloud cloud(disk);
  const Discretization d = discretize(cloud, s.param, options(400));
  const int leaves = d.tree.leaf_count();
  std::printf("disk chart: %d of %d leaves carry nodes, %zu Gauss points, fit rms %.2g\n", d.node_count(), leaves,
              d.quadrature.size(), d.fit.rms);
  EXPECT_LT(d.node_count(), leaves);               // the far corners have no nodes
  EXPECT_GT(d.node_count(), int(0.785 * leaves));  // but the disk and one ring around it do
  double area = 0;
  for (const QuadraturePoint& q : d.quadrature) {
    area += q.weight;
    EXPECT_LT(q.theta.norm(), 0.5 + 0.1);  // no Gauss point far outside the cloud
  }
  EXPECT_NEAR(area, M_PI / 4, 0.03 * M_PI / 4);
  EXPECT_LT(d.fit.rms, 1e-9);  // a plane is still reproduced (ghost nodes are fitted by extrapolation)
  for (const QuadraturePoint& q : d.quadrature)
    EXPECT_LT((d.reference_position(q.shape) - Vec3(q.theta.x(), q.theta.y(), 0)).norm(), 1e-7);
}

TEST(ReferenceSurface, TooSparseACloudIsAClearError) {
  auto s = testing::plate(1, 1, 60);
  // More nodes than points is refused before any node is placed (each node needs points in its support).
  try {
    discretize(*s.cloud, s.param, options(1600));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nodes = 1600 is more than the cloud's 60 points"), std::string::npos)
        << e.what();
  }
  auto t = testing::plate(1, 1, 500);
  param::Parameterization p = t.param;
  p.theta.pop_back();
  EXPECT_THROW(discretize(*t.cloud, p, options(50)), Error);
  DiscretizationOptions o = options(50);
  o.quadrature_order = 0;
  EXPECT_THROW(discretize(*t.cloud, t.param, o), Error);
}

// A column of coarse leaves at a free side beside finer leaves (three_peaks.off at 400 nodes: corner leaves of
// 60 next to leaves of 30). Of the fine nodes 2.5 and 3.5 of their cells from the side only the first was within
// order + 1 = 3 of its own cells, so only it was widened, and a Gauss point of the coarse leaf near the side saw
// two columns of nodes: "moment matrix singular" whatever eta. The
// widening now reads the coarsest leaf between a node and the side; the quadratic basis is then complete
// there (it reproduces x², y² and xy).
TEST(ReferenceSurface, CoarseLeafBesideFinerOnesAtAFreeSide) {
  auto s = testing::plate(1, 1, 4000);
  QuadtreeOptions qo;
  qo.spacing = 0.25;
  Quadtree tree = Quadtree::build(s.param, qo);
  ASSERT_EQ(tree.leaf_count(), 16);
  // The first column stays coarse (0.25), the rest is split once (0.125): 2:1 balanced.
  for (double x : {-0.125, 0.125, 0.375})
    for (double y : {-0.375, -0.125, 0.125, 0.375}) tree.split(tree.locate(0, Vec2(x, y)));
  ASSERT_TRUE(tree.balanced());
  ASSERT_EQ(tree.cell(tree.locate(0, Vec2(-0.45, -0.45))).size.maxCoeff(), 0.25);
  ASSERT_EQ(tree.leaf_count(), 4 + 12 * 4);
  const Discretization d = rediscretize(*s.cloud, s.param, options(16), tree);
  EXPECT_LT(d.fit.max, 1e-8);  // a plane: the fit is exact (to roundoff) wherever the basis is complete
  for (const Vec2& t : {Vec2(-0.49, -0.49), Vec2(-0.49, -0.3), Vec2(-0.3, -0.49), Vec2(-0.45, -0.4)}) {
    const ShapeValues v = d.shape_functions.evaluate(0, t, 0);
    double xx = 0, xy = 0, yy = 0;
    for (int k = 0; k < v.size(); ++k) {
      const Vec2& q = d.nodes[std::size_t(v.nodes[std::size_t(k)])].theta;
      xx += v.N[k] * q.x() * q.x();
      xy += v.N[k] * q.x() * q.y();
      yy += v.N[k] * q.y() * q.y();
    }
    EXPECT_NEAR(xx, t.x() * t.x(), 1e-9);
    EXPECT_NEAR(xy, t.x() * t.y(), 1e-9);
    EXPECT_NEAR(yy, t.y() * t.y(), 1e-9);
  }
}

}  // namespace
}  // namespace ps::shell
