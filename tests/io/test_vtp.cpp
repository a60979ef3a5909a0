// VTP export: arrays and polylines come back through VTK's own reader.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/vtp.h"

namespace ps::io {

TEST(Vtp, ArraysAndLinesRoundTrip) {
  PointData d;
  for (int i = 0; i < 20; ++i) d.positions.emplace_back(i, 2 * i, 0);
  std::vector<double> s(20), v(40);
  for (int i = 0; i < 20; ++i) s[i] = i * 0.5, v[2 * i] = i, v[2 * i + 1] = -i;
  d.add_scalar("lambda", s);
  d.add("theta", 2, v);
  d.lines.push_back(Polyline{{Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)}, 3});
  d.lines.push_back(Polyline{{Vec3(0, 0, 1), Vec3(1, 0, 1)}, 7, line_kind::crack});
  std::string path = (std::filesystem::temp_directory_path() / "ps_vtp_test.vtp").string();
  write_vtp(path, d);
  PointData r = read_vtp(path);
  ASSERT_EQ(r.positions.size(), 20u);
  const Array* lam = r.find("lambda");
  const Array* th = r.find("theta");
  ASSERT_TRUE(lam && th);
  EXPECT_EQ(th->components, 2);
  EXPECT_DOUBLE_EQ(lam->at(7), 3.5);
  EXPECT_DOUBLE_EQ(th->at(5, 1), -5.0);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(r.lines[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(r.lines[0].points[1].x(), 1.0);
  EXPECT_EQ(r.lines[0].tag, 3);
  EXPECT_EQ(r.lines[0].kind, line_kind::plain);
  EXPECT_EQ(r.lines[1].tag, 7);
  EXPECT_EQ(r.lines[1].kind, line_kind::crack);
  EXPECT_DOUBLE_EQ(r.lines[1].points[1].z(), 1.0);
}

TEST(Vtp, SizeMismatchRejected) {
  PointData d;
  d.positions.resize(3, Vec3::Zero());
  EXPECT_THROW(d.add_scalar("x", {1, 2}), std::exception);
}

}  // namespace ps::io
