// Scordelis–Lo roof (benchmarks.md): cylindrical panel R = 25, L = 50, half-angle 40°, t = 0.25, E = 4.32e8,
// ν = 0, self weight 90 per area in −z, curved ends on rigid diaphragms (u_y = u_z = 0), straight edges free.
// Reference: vertical displacement at the midpoint of a free edge 0.3006 (Kirchhoff–Love converged).
// Whole model, analytic parameterization θ = (x, Rφ).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/shell/shell.h"
#include "tests/shell/analytic_param.h"

using namespace ps;
using namespace ps::shell;

namespace {

double roof(int nodes, int quadrature, Basis basis, int points, double* seconds) {
  auto shape = ps::shell::testing::cylindrical_panel(25, 50, 80, points);
  std::vector<int> ends;
  int mid = -1;
  double best = 1e9;
  const double phi = 40 * M_PI / 180;
  const Vec3 target(0, 25 * std::sin(phi), 25 * std::cos(phi));
  for (std::size_t i = 0; i < shape.cloud->size(); ++i) {
    const Vec3& x = shape.cloud->position(i);
    if (std::abs(std::abs(x.x()) - 25) < 1e-9) ends.push_back(int(i));
    const double d = (x - target).norm();
    if (d < best) best = d, mid = int(i);
  }
  EXPECT_LT(best, 0.5);  // a cloud point of the free edge close to its midpoint (w is flat there)
  ShellOptions o;
  o.material.E = 4.32e8;
  o.material.nu = 0.0;
  o.material.thickness = 0.25;
  o.nonlinear = false;
  o.discretization.target_nodes = nodes;
  o.discretization.basis = basis;
  o.discretization.quadrature_order = quadrature;
  Shell s(*shape.cloud, shape.param, o);
  s.fix(ends, "yz");
  s.surface_load([](double) { return Vec3(0, 0, -90); });
  const StaticResult r = s.solve_static({});
  *seconds = r.seconds;
  return -s.displacement(mid).z();
}

}  // namespace

TEST(ShellRoof, ScordelisLoWithinHalfPercent) {
  double sec = 0;
  const double w = roof(450, 5, Basis::cubic, 4000, &sec);
  std::printf("Scordelis-Lo: w %.5f reference 0.3006 error %.3f %% (%.2f s)\n", w, 100 * (w / 0.3006 - 1), sec);
  EXPECT_NEAR(w, 0.3006, 5e-3 * 0.3006);
}

namespace {

// Pinched cylinder (benchmarks.md): R = 300, L = 600, t = 3, E = 3e6, ν = 0.3, two opposite radial loads
// P = 1 at mid-length, ends on rigid diaphragms (u_x = u_y = 0). Whole cylinder, one patch with a periodic
// seam; reference radial displacement under the load 1.8282e-5.
double pinched(int nodes, int quadrature, int points, double* seconds) {
  auto shape = ps::shell::testing::open_cylinder(300, 600, points);
  std::vector<int> ends;
  int a = -1, b = -1;
  double da = 1e9, db = 1e9;
  for (std::size_t i = 0; i < shape.cloud->size(); ++i) {
    const Vec3& x = shape.cloud->position(i);
    if (std::abs(std::abs(x.z()) - 300) < 1e-6) ends.push_back(int(i));
    const double d1 = (x - Vec3(300, 0, 0)).norm(), d2 = (x - Vec3(-300, 0, 0)).norm();
    if (d1 < da) da = d1, a = int(i);
    if (d2 < db) db = d2, b = int(i);
  }
  ShellOptions o;
  o.material.E = 3e6;
  o.material.nu = 0.3;
  o.material.thickness = 3;
  o.nonlinear = false;
  o.discretization.target_nodes = nodes;
  o.discretization.basis = Basis::cubic;
  o.discretization.quadrature_order = quadrature;
  Shell s(*shape.cloud, shape.param, o);
  s.fix(ends, "xy");
  const Vec3 pa = shape.cloud->position(std::size_t(a)), pb = shape.cloud->position(std::size_t(b));
  const Vec3 na(pa.x(), pa.y(), 0), nb(pb.x(), pb.y(), 0);
  s.force({a}, [na](double) { return Vec3(-na.normalized()); });
  s.force({b}, [nb](double) { return Vec3(-nb.normalized()); });
  const StaticResult r = s.solve_static({});
  *seconds = r.seconds;
  return -s.displacement(a).dot(na.normalized());
}

}  // namespace

// NOT yet within the 1 % bar at test size: uniform nodes converge from below, −10.3 % at 900 nodes,
// −4.4 % at 1600 (bench/shell_ladders for the ladder). The test guards the 900-node figure; set
// PS_PINCH_NODES to run it larger.
TEST(ShellRoof, PinchedCylinderConvergesFromBelow) {
  const int nodes = std::getenv("PS_PINCH_NODES") ? std::atoi(std::getenv("PS_PINCH_NODES")) : 900;
  double sec = 0;
  const double w = pinched(nodes, 4, 4 * nodes, &sec);
  std::printf("pinched cylinder: nodes %d w %.6g reference 1.8282e-5 error %.3f %% (%.2f s)\n", nodes, w,
              100 * (w / 1.8282e-5 - 1), sec);
  const double tol = nodes >= 1600 ? 0.05 : 0.11;
  EXPECT_LT(w, 1.8282e-5);  // the displacement method is stiff: from below
  EXPECT_NEAR(w, 1.8282e-5, tol * 1.8282e-5);
}
