// Gradient and Hodge star on points (paper §3.3): exact on linear functions in the plane, first-order
// accurate on curved surfaces, and smooth across a cut for multivalued functions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/param/operators.h"
#include "core/pointcloud/shapes.h"
#include "tests/param/analytic.h"

using namespace ps;
using namespace ps::param;
namespace shapes = ps::pointcloud::shapes;

TEST(ParamGradient, ExactOnLinearFunctionsInThePlane) {
  auto c = shapes::plate(2, 1, {2000, 3});
  GradientOperator g(c, 16);
  Eigen::VectorXd f(c.size());
  const Vec3 a(0.7, -1.3, 0);
  for (std::size_t i = 0; i < c.size(); ++i) f[Eigen::Index(i)] = a.dot(c.position(i)) + 5;
  const Points grad = g.gradient(f);
  double worst = 0;
  for (const Vec3& v : grad) worst = std::max(worst, (v - a).norm());
  EXPECT_LT(worst, 1e-10);
}

TEST(ParamGradient, TangentProjectionOnTheSphere) {
  auto c = shapes::sphere(1, {4000, 2});
  GradientOperator g(c, 16);
  Eigen::VectorXd f(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) f[Eigen::Index(i)] = c.position(i).z();
  const Points grad = g.gradient(f);
  double err = 0, ref = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3 n = c.position(i).normalized();
    const Vec3 exact = Vec3::UnitZ() - n.z() * n;  // tangent projection of ∇z
    err += (grad[i] - exact).squaredNorm();
    ref += exact.squaredNorm();
    EXPECT_LT(std::abs(grad[i].dot(n)), 1e-6);     // tangent
  }
  // First order in the spacing (~0.056 here): measured 0.6 % rms at 4000 points.
  EXPECT_LT(std::sqrt(err / ref), 0.02);
}

TEST(ParamGradient, MultivaluedAcrossACut) {
  const double R = 2, r = 1;
  auto c = shapes::torus(R, r, {6000, 5});
  const Cut cut = analytic::meridian_cut(c, 0.5);
  GradientOperator g(c, 16);
  // Stored as 1 on τ⁺ (u = 0+) decreasing to 0 on τ⁻ (u = 2π-): f = 1 - u/2π.
  Eigen::VectorXd f(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    double u = std::atan2(c.position(i).y(), c.position(i).x());
    if (u < 0) u += 2 * M_PI;
    f[Eigen::Index(i)] = 1 - u / (2 * M_PI);
  }
  const Points with = g.gradient(f, &cut);
  const Points without = g.gradient(f);
  double worst_in_band = 0, worst_without = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c.position(i);
    const double rho = std::hypot(p.x(), p.y());
    const Vec3 exact = -Vec3(-p.y(), p.x(), 0) / (rho * rho * 2 * M_PI);
    if (cut.side[i]) {
      worst_in_band = std::max(worst_in_band, (with[i] - exact).norm() / exact.norm());
      worst_without = std::max(worst_without, (without[i] - exact).norm() / exact.norm());
    }
  }
  EXPECT_LT(worst_in_band, 0.05);   // unwrapped: as accurate as anywhere
  EXPECT_GT(worst_without, 1.0);    // not unwrapped: the jump dominates next to the cut
}

TEST(ParamGradient, HodgeStarRotatesByRightAngle) {
  auto c = shapes::torus(2, 1, {3000, 1});
  GradientOperator g(c, 16);
  Eigen::VectorXd f(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) f[Eigen::Index(i)] = c.position(i).x() + 0.3 * c.position(i).z();
  const Points v = g.gradient(f);
  const Points s = hodge_star(c.normals(), v);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR(s[i].dot(v[i]), 0, 1e-9 * (1 + v[i].squaredNorm()));
    EXPECT_NEAR(s[i].norm(), v[i].norm(), 1e-6 * (1 + v[i].norm()));
    EXPECT_GE(v[i].cross(s[i]).dot(c.normals()[i]), -1e-12);  // counter-clockwise about n
  }
}

TEST(ParamGradient, RejectsTooFewPoints) {
  auto c = shapes::plate(1, 1, {200, 1});
  EXPECT_THROW(GradientOperator(c, 250), ps::Error);
  EXPECT_THROW(GradientOperator(c, 2), ps::Error);
}

// A flat wall sampled in vertex columns 1 apart, 0.34 apart along each column (three_peaks.off's side walls:
// its vertices sit in columns): the 16 neighbours of a point of the first or last column lie on two columns,
// so u and u² are one column of the quadratic fit. Those points take the linear fit (exact on linear
// functions too) instead of the operator refusing the cloud; the other points keep the quadratic one.
TEST(ParamGradient, TwoColumnNeighbourhoodsTakeTheLinearFit) {
  Points x, nrm;
  const int columns = 8, rows = 40;
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r) {
      x.push_back(Vec3(c * 1.0, r * 0.34, 0.0));
      nrm.push_back(Vec3::UnitZ());
    }
  pointcloud::Cloud cloud(x, nrm);
  GradientOperator g(cloud, 16);
  // Points of the outer columns away from the corners see their own column and the next one only.
  EXPECT_GE(g.linear_points(), std::size_t(2 * (rows - 8)));
  EXPECT_LT(g.linear_points(), std::size_t(columns * rows / 2));
  Eigen::VectorXd f(cloud.size()), q(cloud.size());
  const Vec3 a(0.7, -1.3, 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    f[Eigen::Index(i)] = a.dot(cloud.position(i)) + 5;
    q[Eigen::Index(i)] = cloud.position(i).y() * cloud.position(i).y();
  }
  double worst = 0;
  for (const Vec3& v : g.gradient(f)) worst = std::max(worst, (v - a).norm());
  EXPECT_LT(worst, 1e-10);
  // Inside (three columns in every stencil) the quadratic fit is exact on y²: ∂y = 2y.
  const Points gq = g.gradient(q);
  const std::size_t mid = std::size_t(columns / 2) * rows + rows / 2;
  EXPECT_NEAR(gq[mid].y(), 2 * cloud.position(mid).y(), 1e-9);
  // Order 1 (the paper's fit) never needs the fallback.
  EXPECT_EQ(GradientOperator(cloud, 16, 1).linear_points(), 0u);
}
