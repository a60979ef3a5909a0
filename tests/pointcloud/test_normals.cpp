// Estimated normals agree with the analytic ones, sign included.
#include <gtest/gtest.h>

#include <cmath>

#include "core/pointcloud/cloud.h"
#include "core/pointcloud/shapes.h"

namespace ps::pointcloud {

namespace {
// Fraction of points whose estimated normal is within `deg` of the analytic one (sign included).
double fraction_within(const Cloud& generated, double deg) {
  Cloud bare(generated.positions());  // positions only: normals must be estimated
  NormalOptions o;
  o.k = 16;
  bare.estimate_normals(o);
  std::size_t ok = 0;
  for (std::size_t i = 0; i < bare.size(); ++i)
    if (bare.normals()[i].dot(generated.normals()[i]) >= std::cos(deg * M_PI / 180)) ++ok;
  return double(ok) / double(bare.size());
}
}  // namespace

TEST(Normals, SphereWithinTwoDegrees) {
  EXPECT_GE(fraction_within(shapes::sphere(1.0, {4000, 1}), 2.0), 0.99);
}

TEST(Normals, TorusWithinTwoDegrees) {
  EXPECT_GE(fraction_within(shapes::torus(2.0, 1.0, {8000, 2}), 2.0), 0.99);
}

TEST(Normals, JetMethodAlsoOriented) {
  Cloud s = shapes::sphere(1.0, {3000, 3});
  Cloud bare(s.positions());
  bare.estimate_normals({16, "jet"});
  std::size_t ok = 0;
  for (std::size_t i = 0; i < bare.size(); ++i) ok += bare.normals()[i].dot(s.normals()[i]) > 0.999;
  EXPECT_GE(double(ok) / double(bare.size()), 0.99);
}

TEST(Normals, TooFewPointsIsAnError) {
  Cloud c(Points{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  EXPECT_THROW(c.normals(), std::exception);
}

}  // namespace ps::pointcloud
