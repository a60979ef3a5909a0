// Lazy stages on a cloud: nothing is computed that was not asked for.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/stage.h"
#include "core/io/read_points.h"
#include "core/io/vtp.h"
#include "core/pointcloud/cloud.h"
#include "core/pointcloud/shapes.h"

namespace ps::pointcloud {

TEST(CloudStages, LoadAndExportComputeNothing) {
  std::string path = (std::filesystem::temp_directory_path() / "ps_stage_cloud.ply").string();
  {
    Cloud gen = shapes::sphere(1, {500, 1});
    io::PointData d;
    d.positions = gen.positions();  // no normals in the file
    io::write_points(path, d);
  }
  reset_stage_counts();
  io::ReadResult r = io::read_points(path);
  Cloud c(std::move(r.data.positions), std::move(r.data.normals));
  io::PointData out;
  out.positions = c.positions();
  io::write_vtp(path + ".vtp", out);
  EXPECT_EQ(stage_count("normals"), 0);
  EXPECT_EQ(stage_count("neighbours"), 0);
  EXPECT_EQ(stage_count("kdtree"), 0);
}

TEST(CloudStages, ChangingKRecomputesNeighboursOnce) {
  Cloud c = shapes::sphere(1, {1000, 1});
  reset_stage_counts();
  c.neighbours(16);
  c.neighbours(16);
  EXPECT_EQ(stage_count("neighbours"), 1);
  EXPECT_EQ(stage_count("kdtree"), 1);
  c.neighbours(30);
  c.neighbours(30);
  EXPECT_EQ(stage_count("neighbours"), 2);
  EXPECT_EQ(stage_count("kdtree"), 1);  // the tree does not depend on k
}

TEST(CloudStages, NormalParametersInvalidateDownstream) {
  Cloud c(shapes::sphere(1, {1000, 1}).positions());
  reset_stage_counts();
  c.frames();
  c.frames();
  EXPECT_EQ(stage_count("normals"), 1);
  EXPECT_EQ(stage_count("frames"), 1);
  c.estimate_normals({20, "pca"});
  c.frames();
  EXPECT_EQ(stage_count("normals"), 2);
  EXPECT_EQ(stage_count("frames"), 2);
  // Given normals are used as they are: no estimation.
  Cloud g = shapes::sphere(1, {1000, 1});
  reset_stage_counts();
  g.boundaries();
  EXPECT_EQ(stage_count("normals"), 0);
  EXPECT_EQ(stage_count("boundaries"), 1);
}

}  // namespace ps::pointcloud
