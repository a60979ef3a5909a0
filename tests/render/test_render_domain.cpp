// The domain view of a parameterized torus shows a checkerboard whose squares stay
// squares, measured in the rendered image. Here the parameterization is the analytic conformal one of
// the torus of revolution (docs/param.md): θ = (u, w(v)), w(v) = 2r/√(R²−r²) · atan(√((R−r)/(R+r)) tan(v/2)),
// so the image can be checked against exact sizes; test_render_param_domain.cpp does the same on the
// parameterization ps.parameterize computes from the points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/pointcloud/shapes.h"
#include "core/render/render.h"
#include "render_test_util.h"

namespace ps::render {
namespace {

constexpr double R = 2, r = 1;

Vec2 torus_theta(const Vec3& p) {
  double u = std::atan2(p.y(), p.x());
  double v = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
  double w = 2 * r / std::sqrt(R * R - r * r) * std::atan(std::sqrt((R - r) / (R + r)) * std::tan(0.5 * v));
  return {u, w};
}

Scene torus_domain_scene(int n) {
  auto cloud = pointcloud::shapes::torus(R, r, {n, 3});
  Scene s;
  s.view = View::domain;
  std::vector<double> lambda;
  Points position;
  for (const auto& p : cloud.positions()) {
    Vec2 t = torus_theta(p);
    s.points.positions.emplace_back(t.x(), t.y(), 0.0);
    lambda.push_back(std::hypot(p.x(), p.y()));  // conformal factor R + r cos v
    position.push_back(p);
  }
  s.points.add_scalar("lambda", lambda);
  s.points.add_vectors("position", position);
  double half_w = M_PI * r / std::sqrt(R * R - r * r);
  s.patch_rects.push_back(Eigen::AlignedBox2d(Vec2(-M_PI, -half_w), Vec2(M_PI, half_w)));
  s.title = "torus domain";
  return s;
}

// Without checker_size the squares are about 1/16 of θ1's extent, in the count (12..24) that also fits θ2's
// extent: the torus's θ2 period is 0.577 of θ1's, so 16 squares would leave a row of 0.24 of a square at the
// seam (a sliver of the other phase that reads as a defect); 19 leave 0.03.
TEST(RenderDomain, DefaultCheckerSizeFitsBothPeriods) {
  test::no_display();
  Scene s = torus_domain_scene(8000);
  ImageOptions o;
  o.file = test::out_dir() + "/torus_domain_default_checker.png";
  o.width = 400;
  o.height = 300;
  o.color = "checkerboard";
  const RenderInfo info = render_png(s, o);
  double lo1 = HUGE_VAL, hi1 = -HUGE_VAL, lo2 = HUGE_VAL, hi2 = -HUGE_VAL;
  for (const Vec3& t : s.points.positions)
    lo1 = std::min(lo1, t.x()), hi1 = std::max(hi1, t.x()), lo2 = std::min(lo2, t.y()), hi2 = std::max(hi2, t.y());
  const double columns = (hi1 - lo1) / info.checker_size, rows = (hi2 - lo2) / info.checker_size;
  EXPECT_NEAR(columns, std::round(columns), 1e-9);
  EXPECT_GE(std::round(columns), 12);
  EXPECT_LE(std::round(columns), 24);
  EXPECT_NEAR(rows, std::round(rows), 0.05) << columns << " columns";
}

TEST(RenderDomain, CheckerboardSquaresStaySquare) {
  test::no_display();
  Scene s = torus_domain_scene(30000);
  ImageOptions o;
  o.file = test::out_dir() + "/torus_domain_checker.png";
  o.width = 800;
  o.height = 500;
  o.color = "checkerboard";
  const double size = 2 * M_PI / 16;
  o.checker_size = size;
  RenderInfo info = render_png(s, o);
  EXPECT_DOUBLE_EQ(info.checker_size, size);
  Image im = read_png(o.file);
  ASSERT_EQ(im.width, 800);

  // Pixels per θ unit from the patch rectangle's black outline (2π wide), below the title.
  test::CheckerMeasure m = test::measure_checkerboard(im);
  double px_per_unit = (m.right - m.left) / (2 * M_PI);
  double height_units = (m.bottom - m.top) / px_per_unit;
  // The domain is 2π × 2π r/√(R²−r²) (the torus's periods): its aspect ratio survives the view.
  EXPECT_NEAR(height_units, 2 * M_PI * r / std::sqrt(R * R - r * r), 0.03);
  ASSERT_GT(m.h_runs, 100u);
  ASSERT_GT(m.v_runs, 100u);
  double expected = size * px_per_unit;
  EXPECT_NEAR(m.h / m.v, 1.0, 0.06) << "squares are " << m.h << " x " << m.v << " pixels";
  EXPECT_NEAR(m.h, expected, 0.08 * expected);
  EXPECT_NEAR(m.v, expected, 0.08 * expected);
}

TEST(RenderDomain, ExtrasAndFieldsRender) {
  test::no_display();
  Scene s = torus_domain_scene(8000);
  s.nodes = {Vec3(0, 0, 0), Vec3(1, 0.5, 0), Vec3(-1, -0.5, 0)};
  s.supports = {Eigen::AlignedBox2d(Vec2(-0.3, -0.3), Vec2(0.3, 0.3))};
  io::Polyline crack;
  crack.points = {Vec3(-2, -1, 0), Vec3(-1, 0, 0), Vec3(0.5, 1.2, 0)};
  s.cracks.push_back(crack);
  s.zeros = {Vec3(2, 1, 0)};
  ImageOptions o;
  o.width = 600;
  o.height = 400;
  for (const char* field : {"lambda", "theta1", "theta2", "z", "solid"}) {
    o.color = field;
    RenderInfo info;
    Image im = render_image(s, o, &info);
    EXPECT_EQ(info.field, field);
    EXPECT_EQ(im.width, 600);
    if (std::string(field) == "lambda") {
      EXPECT_NEAR(info.min, R - r, 0.02);
      EXPECT_NEAR(info.max, R + r, 0.02);
    }
    if (std::string(field) == "z") {  // a domain view's x/y/z are the 3-D positions
      EXPECT_NEAR(info.min, -r, 0.02);
      EXPECT_NEAR(info.max, r, 0.02);
    }
  }
  // theta1 isolines in the domain are straight vertical lines, one per level (16 levels: 17 lines, the
  // outermost on the domain's edges, which the patch outline also covers).
  o.color = "theta1";
  o.colorbar = false;
  s.nodes.clear();
  s.supports.clear();
  s.cracks.clear();
  s.zeros.clear();
  Image iso = render_image(s, o);
  write_png(test::out_dir() + "/torus_domain_isolines.png", iso);
  int line_columns = 0;
  bool prev = false;
  for (int x = 0; x < iso.width; ++x) {
    long dark = test::count_pixels(iso, x, 100, x + 1, 300, [](auto p) { return p[0] < 110 && p[1] < 110 && p[2] < 110; });
    bool on = dark > 190;  // dark over (almost) the whole height: a vertical line
    if (on && !prev) ++line_columns;
    prev = on;
  }
  EXPECT_GE(line_columns, 15);
  EXPECT_LE(line_columns, 17);
  o.colorbar = true;
  s = torus_domain_scene(8000);
  s.cracks.push_back(crack);
  s.zeros = {Vec3(2, 1, 0)};

  // Crack polyline: dark red pixels along its middle segment.
  o.color = "solid";
  o.file = test::out_dir() + "/torus_domain_extras.png";
  render_png(s, o);
  Image im = read_png(o.file);
  long crack_px = test::count_pixels(im, 0, 0, 600, 400, [](auto p) { return p[0] > 60 && p[0] < 120 && p[1] < 30 && p[2] < 40; });
  EXPECT_GT(crack_px, 100);
  long zero_px = test::count_pixels(im, 0, 0, 600, 400, [](auto p) { return p[0] > 200 && p[1] < 40 && p[2] < 40; });
  EXPECT_GT(zero_px, 20);
}

// The surface view of the same parameterization: the checkerboard drawn on the torus (squares there
// too, since the map is conformal), with the paper's markers: pink balls at constraints, blue arrows at
// forces.
TEST(RenderSurfaceChecker, TorusCheckerboardWithMarkers) {
  test::no_display();
  auto cloud = pointcloud::shapes::torus(R, r, {20000, 4});
  Scene s;
  s.points.positions = cloud.positions();
  s.points.normals = cloud.normals();
  std::vector<double> theta;
  for (const auto& p : cloud.positions()) {
    Vec2 t = torus_theta(p);
    theta.push_back(t.x());
    theta.push_back(t.y());
  }
  s.points.add("theta", 2, theta);
  s.markers.constraints = {Vec3(R + r, 0, 0), Vec3(0, R + r, 0)};
  s.markers.force_points = {Vec3(-(R + r), 0, 0)};
  s.markers.forces = {Vec3(0, 0, -10)};
  ImageOptions o;
  o.file = test::out_dir() + "/torus_surface_checker.png";
  o.width = 640;
  o.height = 480;
  o.color = "checkerboard";
  o.checker_size = 2 * M_PI / 24;
  o.title = "torus, conformal checkerboard";
  render_png(s, o);
  Image im = read_png(o.file);
  auto pink = [](auto p) { return p[0] > 180 && p[1] > 50 && p[1] < 150 && p[2] > 100 && p[2] < 220 && p[0] > p[2] + 20; };
  auto blue = [](auto p) { return p[2] > 120 && p[0] < 60 && p[1] < 110 && p[2] > p[1] + 40; };
  auto red = [](auto p) { return p[0] > 90 && p[1] < 60 && p[2] < 60; };
  auto light = [](auto p) { return p[0] > 150 && std::abs(p[0] - p[1]) < 12 && std::abs(p[1] - p[2]) < 15 && p[0] < 250; };
  EXPECT_GT(test::count_pixels(im, 0, 0, 640, 480, pink), 30) << "no constraint balls";
  EXPECT_GT(test::count_pixels(im, 0, 0, 640, 480, blue), 30) << "no force arrow";
  EXPECT_GT(test::count_pixels(im, 0, 0, 640, 480, red), 5000);
  EXPECT_GT(test::count_pixels(im, 0, 0, 640, 480, light), 5000);
}

}  // namespace
}  // namespace ps::render
