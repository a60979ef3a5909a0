// The scan-like samplings of the shape generators: i.i.d. random points, graded density, Gaussian noise.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/pointcloud/cloud.h"
#include "core/pointcloud/knn.h"
#include "core/pointcloud/shapes.h"

namespace ps::pointcloud {

namespace {
using Distribution = shapes::Sampling::Distribution;

shapes::Sampling random_sampling(int n, std::uint64_t seed, double grading = 1, double noise = 0) {
  shapes::Sampling s{n, seed};
  s.distribution = Distribution::random;
  s.grading = grading;
  s.noise = noise;
  return s;
}

// Share of the points whose nearest neighbour is nearer than half the mean nearest-neighbour distance:
// 1 - exp(-pi / 16) = 0.178 for i.i.d. points in the plane (Poisson process), none for blue noise.
double crowded_share(const Cloud& c) {
  const Neighbours& nb = c.neighbours(1);
  const double half = 0.5 * c.spacing();
  std::size_t crowded = 0;
  for (std::size_t i = 0; i < c.size(); ++i) crowded += nb.dist_of(i)[0] < half ? 1 : 0;
  return double(crowded) / double(c.size());
}

double torus_distance(const Vec3& p) { return std::hypot(std::hypot(p.x(), p.y()) - 2, p.z()) - 1; }
}  // namespace

TEST(ScanSampling, RandomPointsAreOnTheSurfaceWithPoissonGaps) {
  Cloud t = shapes::torus(2, 1, random_sampling(8000, 3));
  ASSERT_EQ(t.size(), 8000u);
  for (const Vec3& p : t.positions()) EXPECT_NEAR(torus_distance(p), 0, 1e-12);
  EXPECT_TRUE(t.normals_given());
  EXPECT_NEAR(crowded_share(t), 0.178, 0.02);
  EXPECT_LT(crowded_share(shapes::torus(2, 1, {8000, 3})), 0.01);
}

TEST(ScanSampling, GradedDensityFollowsTheRampInX) {
  // Relative to a uniform random sample, the density at x is w(x) = 1 + 3 (x + 3) / 6 up to a constant, so
  // the two end slabs' count ratio is the ratio of w's sums over the uniform sample's points in them.
  Cloud u = shapes::torus(2, 1, random_sampling(40000, 5));
  Cloud g = shapes::torus(2, 1, random_sampling(40000, 6, 4));
  auto w = [](double x) { return 1 + 3 * (x + 3) / 6; };
  double wl = 0, wh = 0;
  int gl = 0, gh = 0;
  for (const Vec3& p : u.positions()) {
    if (p.x() < -2) wl += w(p.x());
    if (p.x() > 2) wh += w(p.x());
  }
  for (const Vec3& p : g.positions()) gl += p.x() < -2 ? 1 : 0, gh += p.x() > 2 ? 1 : 0;
  double expected = wh / wl;
  EXPECT_NEAR(double(gh) / double(gl) / expected, 1.0, 0.08);
  EXPECT_GT(double(gh) / double(gl), 2.5);  // about 3: a 4:1 ramp seen over slabs a sixth of the width
}

TEST(ScanSampling, NoiseHasTheAskedDeviationAndNoNormals) {
  Cloud clean = shapes::torus(2, 1, random_sampling(20000, 9));
  Cloud noisy = shapes::torus(2, 1, random_sampling(20000, 9, 1, 0.25));
  ASSERT_EQ(noisy.size(), clean.size());
  EXPECT_FALSE(noisy.normals_given());
  // Same seed: the same clean points, then the noise; its per-coordinate deviation is 0.25 spacing.
  double s2 = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) s2 += (noisy.position(i) - clean.position(i)).squaredNorm();
  double sigma = std::sqrt(s2 / (3.0 * double(clean.size())));
  EXPECT_NEAR(sigma / (0.25 * clean.spacing()), 1.0, 0.02);
}

TEST(ScanSampling, BadOptionsAreClearErrors) {
  shapes::Sampling graded_blue{5000, 1};
  graded_blue.grading = 4;
  EXPECT_THROW(shapes::torus(2, 1, graded_blue), Error);
  EXPECT_THROW(shapes::torus(2, 1, random_sampling(5000, 1, 0.5)), Error);
  EXPECT_THROW(shapes::torus(2, 1, random_sampling(5000, 1, 1, -0.1)), Error);
}

}  // namespace ps::pointcloud
