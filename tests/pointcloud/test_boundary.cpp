// Boundary loops on generated shapes and on libcgal-demo's real models.
#include <gtest/gtest.h>

#include "core/io/read_points.h"
#include "core/pointcloud/cloud.h"
#include "core/pointcloud/shapes.h"
#include "tests/pointcloud/opened_bunny.h"

namespace ps::pointcloud {

namespace {
Cloud load(const char* name) {
  io::ReadResult r = io::read_points(std::string(POINTSHELL_TEST_DATA) + "/data/meshes/" + name);
  return Cloud(std::move(r.data.positions), std::move(r.data.normals));
}
}  // namespace

TEST(Boundary, GeneratedShapes) {
  EXPECT_EQ(shapes::cylinder(1, 2, {4000, 1}).boundaries().loops.size(), 2u);
  EXPECT_EQ(shapes::plate(1, 1, {2000, 1}).boundaries().loops.size(), 1u);
  EXPECT_EQ(shapes::torus(2, 1, {5000, 1}).boundaries().loops.size(), 0u);
  EXPECT_EQ(shapes::sphere(1, {3000, 1}).boundaries().loops.size(), 0u);
  EXPECT_EQ(shapes::hemisphere(1, 18, {4000, 1}).boundaries().loops.size(), 2u);
  EXPECT_EQ(shapes::cylindrical_panel(25, 50, 80, {3000, 1}).boundaries().loops.size(), 1u);
}

TEST(Boundary, LoopsAreOrderedAlongTheBoundary) {
  // On the open cylinder's rim, consecutive loop points are close: no jumps across the circle.
  Cloud c = shapes::cylinder(1, 2, {4000, 1});
  const auto& loops = c.boundaries().loops;
  ASSERT_EQ(loops.size(), 2u);
  double h = c.spacing();
  for (const auto& loop : loops) {
    double longest = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      double d = (c.position(std::size_t(loop[i])) - c.position(std::size_t(loop[(i + 1) % loop.size()]))).norm();
      longest = std::max(longest, d);
    }
    EXPECT_LT(longest, 4 * h);
    EXPECT_NEAR(std::abs(c.position(std::size_t(loop[0])).z()), 1.0, 2 * h);
  }
}

TEST(Boundary, RealModels) {
  // Loop counts of the meshes' own boundary edges: 4, 7 and 0 (checked with their faces).
  EXPECT_EQ(load("mech-holes-shark.off").boundaries().loops.size(), 4u);
  EXPECT_EQ(load("bunny00.off").boundaries().loops.size(), 0u);
  // holes.off's smallest hole is 16 vertices round, about 5 spacings across: narrower than the
  // default neighbourhood's reach, it needs the smaller k = 16 to be told from a sampling gap.
  Cloud holes = load("holes.off");
  EXPECT_EQ(holes.boundaries().loops.size(), 6u);
  BoundaryOptions fine;
  fine.k = 16;
  holes.set_boundary_options(fine);
  EXPECT_EQ(holes.boundaries().loops.size(), 7u);
}

TEST(Boundary, BunnyOpenedAtEarsAndBottom) {
  // The paper's Fig. 4: the bunny opened at the two ear tips and at the bottom has 3 boundaries.
  const Cloud opened = test::opened_bunny();
  EXPECT_EQ(opened.boundaries().loops.size(), 3u);
}

}  // namespace ps::pointcloud
