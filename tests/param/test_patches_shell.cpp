// the genus-2 patch decomposition feeds the shell stage — quadtree nodes on every
// cylinder, supports across the seams (core/shell/seam_map), shape functions at every cloud point.
#include <gtest/gtest.h>

#include <cmath>

#include "core/param/parameterize.h"
#include "core/pointcloud/shapes.h"
#include "core/shell/discretization.h"

using namespace ps;

TEST(PatchesShell, DiscretizeTheDoubleTorus) {
  pointcloud::shapes::Sampling s;
  s.n = 10000;
  auto c = pointcloud::shapes::double_torus(1.0, 0.3, s);
  auto p = param::parameterize(c);
  ASSERT_EQ(p.genus, 2);
  ASSERT_GE(p.patches.size(), 2u);
  shell::DiscretizationOptions o;
  o.target_nodes = 400;
  auto d = shell::discretize(c, p, o);
  std::vector<int> per_patch(p.patches.size(), 0);
  for (const auto& n : d.nodes) ++per_patch[std::size_t(n.patch)];
  for (int k : per_patch) EXPECT_GT(k, 10);
  // Shape functions at every cloud point, including those next to a seam whose supports come from the
  // neighbouring cylinder: partition of unity and a reference surface close to the points.
  ASSERT_EQ(d.cloud_points.size(), c.size());
  double worst = 0;
  for (const auto& sv : d.cloud_points) worst = std::max(worst, std::abs(sv.N.sum() - 1));
  EXPECT_LT(worst, 1e-8);
  // Measured: rms 0.057 (1.0 % of the bounding-box diagonal) at 403 nodes, 0.046 at 757, 0.037 at 927
  // (node spacing ≈ the tube radius 0.3 at 400 nodes). The largest error (0.7, near a corner of the big
  // cylinder where its slice meets its top seam) does not shrink with more nodes: docs/topology.md.
  EXPECT_LT(d.fit.relative_rms, 0.02);
  std::printf("nodes %zu, fit rms %.3g (relative %.3g), max %.3g\n", d.nodes.size(), d.fit.rms, d.fit.relative_rms,
              d.fit.max);
}
