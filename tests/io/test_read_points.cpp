// Readers: every format round-trips, faces are ignored, real models load with the right counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/io/read_points.h"

namespace fs = std::filesystem;

namespace ps::io {

namespace {
std::string tmp(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "ps_io_test";
  fs::create_directories(d);
  return (d / name).string();
}
PointData sample(bool normals) {
  PointData d;
  for (int i = 0; i < 50; ++i) {
    d.positions.emplace_back(std::cos(i * 0.3), std::sin(i * 0.7), 0.01 * i);
    if (normals) d.normals.push_back(Vec3(1, i, 2).normalized());
  }
  return d;
}
std::string data_file(const char* name) { return std::string(POINTSHELL_TEST_DATA) + "/data/meshes/" + name; }
}  // namespace

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, PositionsAndNormalsSurvive) {
  for (bool normals : {false, true}) {
    PointData d = sample(normals);
    std::string path = tmp("rt_" + std::to_string(normals) + "." + GetParam());
    write_points(path, d);
    ReadResult r = read_points(path);
    ASSERT_EQ(r.data.positions.size(), d.positions.size());
    EXPECT_EQ(r.data.normals.size(), normals ? d.normals.size() : 0u) << GetParam();
    double tol = GetParam() == "ply" ? 1e-6 : 1e-12;  // binary PLY stores floats
    for (std::size_t i = 0; i < d.positions.size(); ++i) {
      EXPECT_NEAR((r.data.positions[i] - d.positions[i]).norm(), 0, tol);
      if (normals) {
        EXPECT_NEAR((r.data.normals[i] - d.normals[i]).norm(), 0, 1e-6);
      }
    }
  }
}
INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("ply", "xyz", "off", "vtp"));

TEST(ReadPoints, ObjVerticesFacesIgnored) {
  std::string p = tmp("quad.obj");
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                      "f 1//1 2//2 3//3\nf 1//1 3//3 4//4\n";
  ReadResult r = read_points(p);
  ASSERT_EQ(r.data.positions.size(), 4u);
  EXPECT_DOUBLE_EQ(r.data.positions[2].y(), 1.0);
}

TEST(ReadPoints, OffWithNormalsAndCountsOnHeaderLine) {
  std::string p = tmp("n.off");
  std::ofstream(p) << "# comment\nNOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n";
  ReadResult r = read_points(p);
  ASSERT_EQ(r.data.positions.size(), 3u);
  ASSERT_EQ(r.data.normals.size(), 3u);
  EXPECT_DOUBLE_EQ(r.data.normals[1].z(), 1.0);
}

TEST(ReadPoints, TruncatedOffSaysHowManyVertices) {
  std::string p = tmp("t.off");
  std::ofstream(p) << "OFF\n5 0 0\n0 0 0\n1 0 0\n";
  try {
    read_points(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("promises 5 vertices, the file holds 2"), std::string::npos) << e.what();
  }
}

TEST(ReadPoints, AsciiPly) {
  std::string p = tmp("a.ply");
  std::ofstream(p) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  ReadResult r = read_points(p);
  EXPECT_EQ(r.data.positions.size(), 3u);
  EXPECT_TRUE(r.data.normals.empty());
}

TEST(ReadPoints, DuplicatesMergedAndCounted) {
  PointData d = sample(false);
  d.positions.push_back(d.positions[3]);
  d.positions.push_back(d.positions[7]);
  d.positions.push_back(d.positions[3]);
  EXPECT_EQ(merge_duplicates(d), 3u);
  EXPECT_EQ(d.positions.size(), 50u);
  // Within 1e-12 of the diagonal (about 3): merged, the first kept; 1e-9 apart: two points.
  const Vec3 p = d.positions[5];
  d.positions.push_back(p + Vec3(1e-12, -1e-12, 0));
  d.positions.push_back(p + Vec3(0, 1e-9, 0));
  d.positions.insert(d.positions.begin(), p + Vec3(0, 0, 2e-12));
  EXPECT_EQ(merge_duplicates(d), 2u);
  ASSERT_EQ(d.positions.size(), 51u);
  EXPECT_EQ(d.positions[0], p + Vec3(0, 0, 2e-12));
  EXPECT_EQ(d.positions.back(), p + Vec3(0, 1e-9, 0));
}

TEST(ReadPoints, RealModelsHaveTheirVertexCounts) {
  // Vertex counts from the OFF headers of libcgal-demo's models.
  struct Case { const char* file; std::size_t vertices; };
  for (Case c : {Case{"bunny00.off", 37706}, Case{"knot1.off", 0}, Case{"femur.off", 0}}) {
    std::ifstream in(data_file(c.file));
    ASSERT_TRUE(bool(in)) << c.file;
    std::string kw;
    std::size_t nv = 0;
    in >> kw >> nv;
    if (c.vertices) {
      EXPECT_EQ(nv, c.vertices) << c.file;
    }
    ReadResult r = read_points(data_file(c.file));
    EXPECT_EQ(r.data.positions.size() + r.duplicates_merged, nv) << c.file;
  }
  EXPECT_EQ(read_points(data_file("bunny00.off")).data.positions.size(), 37706u);
}

}  // namespace ps::io
