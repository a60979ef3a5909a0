// The whole parameterization on the generated shapes with known answers (at
// small sizes): developable shapes map isometrically (θ ∝ arc length), the hemisphere with a hole is an
// annulus, the torus (with analytic cuts, so that this test checks the numerical core alone) gives τ.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/param/parameterize.h"
#include "core/pointcloud/shapes.h"
#include "tests/param/analytic.h"

using namespace ps;
using namespace ps::param;
namespace shapes = ps::pointcloud::shapes;

namespace {
// How far θ is from proportional to the arc-length coordinates `exact` of a developable surface: fit
// θ = A·exact + b by least squares; return max(σ1/σ2 - 1 of A, worst residual / (σ1 · span)).
// Points within 4 % of the span from a corner of the exact rectangle are left out: the generators sample
// the boundary at even spacing and the corner points themselves are not samples (the nearest lie half a
// spacing away), so the discrete domain's corners are cut and the conformal map bends right there.
double isometry_error(const pointcloud::Cloud& c, const Parameterization& p, const std::vector<Vec2>& exact) {
  Eigen::AlignedBox2d box;
  for (const Vec2& e : exact) box.extend(e);
  const double span = box.sizes().maxCoeff();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < c.size(); ++i) {
    bool near_corner = false;
    for (auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::BottomRight, Eigen::AlignedBox2d::TopLeft,
                        Eigen::AlignedBox2d::TopRight})
      near_corner |= (exact[i] - box.corner(corner)).norm() < 0.04 * span;
    if (!near_corner) keep.push_back(i);
  }
  Eigen::MatrixXd X(keep.size(), 3), T(keep.size(), 2);
  for (std::size_t a = 0; a < keep.size(); ++a) {
    X.row(Eigen::Index(a)) << exact[keep[a]].x(), exact[keep[a]].y(), 1;
    T.row(Eigen::Index(a)) << p.theta[keep[a]].x(), p.theta[keep[a]].y();
  }
  const Eigen::MatrixXd A = X.colPivHouseholderQr().solve(T);
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(A.topRows(2));
  const double s1 = svd.singularValues()[0], s2 = svd.singularValues()[1];
  const double resid = (X * A - T).rowwise().norm().maxCoeff() / (s1 * span);
  return std::max(s1 / s2 - 1, resid);
}
}  // namespace

TEST(Parameterize, PlateMapsToItselfUpToScale) {
  auto c = shapes::plate(2, 1, {3000, 1});
  const Parameterization p = parameterize(c);
  EXPECT_EQ(p.genus, 0);
  EXPECT_EQ(p.boundaries, 1);
  EXPECT_EQ(p.forms, 0);
  ASSERT_EQ(p.patches.size(), 1u);
  EXPECT_TRUE(p.seams.empty());
  const Vec2 size = p.patches[0].domain.sizes();
  EXPECT_NEAR(std::max(size.x(), size.y()) / std::min(size.x(), size.y()), 2.0, 2 * 0.005);
  std::vector<Vec2> exact;
  for (std::size_t i = 0; i < c.size(); ++i) exact.emplace_back(c.position(i).x(), c.position(i).y());
  EXPECT_LT(isometry_error(c, p, exact), 0.005);
  EXPECT_LT(p.distortion_mean, 1.005);
}

TEST(Parameterize, CylinderIsAPeriodicRectangle) {
  const double R = 1, L = 3;
  auto c = shapes::cylinder(R, L, {4000, 2});
  const Parameterization p = parameterize(c);
  EXPECT_EQ(p.genus, 0);
  EXPECT_EQ(p.boundaries, 2);
  EXPECT_EQ(p.forms, 1);
  ASSERT_EQ(p.seams.size(), 1u);
  EXPECT_EQ(p.seams[0].patch_a, 0);
  EXPECT_EQ(p.seams[0].patch_b, 0);
  // θ ∝ arc length: the domain is L × 2πR and the seam translation is the circumference.
  const Vec2 size = p.patches[0].domain.sizes();
  const double scale = size.x() / L;
  EXPECT_NEAR(size.y() / (2 * M_PI * R * scale), 1.0, 0.005);
  EXPECT_NEAR(p.seams[0].translation.norm() / (2 * M_PI * R * scale), 1.0, 0.005);
  // θ1 follows z exactly, θ2 the angle (up to the seam).
  double worst = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    worst = std::max(worst, std::abs(p.theta[i].x() / scale - (c.position(i).z() + L / 2)) / L);
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(p.distortion_mean, 1.005);
}

TEST(Parameterize, CylindricalPanelUnrollsToItsArcLength) {
  const double R = 25, len = 50, angle = 80;
  auto c = shapes::cylindrical_panel(R, len, angle, {3000, 3});
  const Parameterization p = parameterize(c);
  EXPECT_EQ(p.boundaries, 1);
  std::vector<Vec2> exact;
  for (std::size_t i = 0; i < c.size(); ++i)
    exact.emplace_back(c.position(i).x(), R * std::atan2(c.position(i).y(), c.position(i).z()));
  EXPECT_LT(isometry_error(c, p, exact), 0.005);
}

TEST(Parameterize, HemisphereWithAHoleIsAnAnnulus) {
  auto c = shapes::hemisphere(1, 30, {4000, 1});
  const Parameterization p = parameterize(c);
  EXPECT_EQ(p.genus, 0);
  EXPECT_EQ(p.boundaries, 2);
  EXPECT_EQ(p.seams.size(), 1u);
  // Conformal (not isometric): λ varies, the map stays angle-preserving.
  EXPECT_LT(p.distortion_mean, 1.01);
  // The exact modulus of the spherical zone between latitudes 0 and 60°: θ1 = ∫ dφ/cos φ = artanh(sin φ)
  // (Mercator), so height/circumference = artanh(sin 60°)/(2π).
  const Vec2 size = p.patches[0].domain.sizes();
  EXPECT_NEAR((size.x() / size.y()) / (std::atanh(std::sin(M_PI / 3)) / (2 * M_PI)), 1.0, 0.01);
}

TEST(Parameterize, TorusModulusWithAnalyticCuts) {
  const double R = 2, r = 1, tau = r / std::sqrt(R * R - r * r);
  auto c = shapes::torus(R, r, {8000, 1});
  ParamOptions o;
  o.cuts = {analytic::meridian_cut(c, 0.6), analytic::longitude_cut(c, R, 0.6)};
  const Parameterization p = parameterize(c, o);
  EXPECT_EQ(p.genus, 1);
  EXPECT_EQ(p.forms, 2);
  EXPECT_EQ(p.seams.size(), 2u);
  const auto t = torus_modulus(p);
  // Ladder (docs/param.md): -0.16 % at 5000, -0.04 % at 20,000 points; 8000 points measured -0.1 %.
  EXPECT_NEAR(t[1] / tau, 1.0, 0.003);
  EXPECT_NEAR(t[0], 0.0, 0.003);
  EXPECT_LT(p.distortion_mean, 1.01);
  double lo = 1e9, hi = 0;
  for (double l : p.lambda) lo = std::min(lo, l), hi = std::max(hi, l);
  EXPECT_NEAR(hi / lo / ((R + r) / (R - r)), 1.0, 0.04);
}

TEST(Parameterize, UmbrellaBaselineIsLessAccurate) {
  auto c = shapes::cylinder(1, 3, {3000, 2});
  ParamOptions o;
  o.laplacian = "umbrella";
  o.k = 12;
  const Parameterization u = parameterize(c, o);
  const Parameterization r = parameterize(c);
  EXPECT_EQ(u.laplacian, "umbrella");
  EXPECT_GT(u.distortion_mean - 1, 3 * (r.distortion_mean - 1));
}

TEST(Parameterize, ExplicitErrors) {
  EXPECT_THROW(parameterize(shapes::plate(1, 1, {200, 1})), ps::Error);         // too sparse for k = 30
  EXPECT_THROW(parameterize(shapes::sphere(1, {2000, 1})), ps::Error);          // closed genus 0
  auto plate = shapes::plate(1, 1, {1500, 1});
  ParamOptions o;
  o.corners = {0, 1, 2};
  EXPECT_THROW(parameterize(plate, o), ps::Error);                              // 3 corners
  o.corners = {};
  o.laplacian = "cotan";
  EXPECT_THROW(parameterize(plate, o), ps::Error);
  o.laplacian = "robust";
  o.combine = {1, 2};
  EXPECT_THROW(parameterize(plate, o), ps::Error);                              // no basis on a disk
}

TEST(Parameterize, GivenCornersAreUsed) {
  auto c = shapes::plate(2, 1, {3000, 1});
  const auto& loop = c.boundaries().loops.at(0);
  // Corners at the plate's corners, but rotated by one: θ1 now runs along the other side.
  std::vector<int> corners;
  for (Vec3 q : {Vec3(-1, -0.5, 0), Vec3(1, -0.5, 0), Vec3(1, 0.5, 0), Vec3(-1, 0.5, 0)}) {
    int best = loop[0];
    for (int i : loop)
      if ((c.position(std::size_t(i)) - q).norm() < (c.position(std::size_t(best)) - q).norm()) best = i;
    corners.push_back(best);
  }
  ParamOptions o;
  o.corners = corners;
  const Parameterization p = parameterize(c, o);
  const Vec2 size = p.patches[0].domain.sizes();
  // The first corner is the origin and the arc to the next corner along the loop is θ2 = 0: starting one
  // corner later swaps which pair of sides θ1 runs between, so the aspect ratio inverts.
  o.corners = {corners[1], corners[2], corners[3], corners[0]};
  const Vec2 rot = parameterize(c, o).patches[0].domain.sizes();
  const double a = size.y() / size.x(), b = rot.y() / rot.x();
  EXPECT_NEAR(std::max(a, b), 2.0, 0.01);
  EXPECT_NEAR(a * b, 1.0, 0.01);
  // The origin is the first corner.
  EXPECT_LT(p.theta[std::size_t(corners[0])].norm(), 0.02 * size.maxCoeff());
}
