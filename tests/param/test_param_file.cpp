// The parameterization cache: a round trip restores every field; a file for another cloud, a truncated
// file and a file of another kind are refused with a clear error; the .vtp export carries the arrays.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/io/vtp.h"
#include "core/param/param_file.h"
#include "core/param/parameterize.h"
#include "core/pointcloud/shapes.h"

using namespace ps;
using namespace ps::param;
namespace shapes = ps::pointcloud::shapes;
namespace fs = std::filesystem;

namespace {
fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("pointshell_param_" + name); }
}  // namespace

TEST(ParamFile, RoundTripAndMismatchRefusal) {
  auto c = shapes::cylinder(1, 2, {2500, 4});
  const Parameterization p = parameterize(c);
  const std::string path = temp("cyl.param").string();
  save_param(path, p);
  const Parameterization q = load_param(path, c);
  ASSERT_EQ(q.theta.size(), p.theta.size());
  for (std::size_t i = 0; i < p.theta.size(); ++i) {
    EXPECT_EQ(q.theta[i], p.theta[i]);
    EXPECT_EQ(q.lambda[i], p.lambda[i]);
    EXPECT_EQ(q.omega1[i], p.omega1[i]);
  }
  EXPECT_EQ(q.genus, p.genus);
  EXPECT_EQ(q.boundaries, p.boundaries);
  EXPECT_EQ(q.laplacian, p.laplacian);
  ASSERT_EQ(q.seams.size(), 1u);
  EXPECT_EQ(q.seams[0].translation, p.seams[0].translation);
  EXPECT_EQ(q.patches[0].domain.max(), p.patches[0].domain.max());
  EXPECT_EQ(q.periods, p.periods);
  EXPECT_EQ(q.stage_seconds.size(), p.stage_seconds.size());

  // Another cloud of the same size: refused.
  auto other = shapes::cylinder(1, 2, {2500, 5});
  try {
    load_param(path, other);
    FAIL() << "a mismatched cloud was accepted";
  } catch (const ps::Error& e) {
    EXPECT_NE(std::string(e.what()).find("another cloud"), std::string::npos) << e.what();
  }
  // Truncated.
  const auto size = fs::file_size(path);
  fs::resize_file(path, size - 40);
  EXPECT_THROW(load_param(path, c), ps::Error);
  // Not a cache at all.
  { std::ofstream(path) << "hello"; }
  EXPECT_THROW(load_param(path, c), ps::Error);
  EXPECT_THROW(load_param(temp("missing.param").string(), c), ps::Error);
  fs::remove(path);
}

TEST(ParamFile, ExportCarriesTheFields) {
  auto c = shapes::plate(1, 1, {1500, 2});
  const Parameterization p = parameterize(c);
  const std::string path = temp("plate.vtp").string();
  export_param(path, c, p);
  const io::PointData d = io::read_vtp(path);
  ASSERT_EQ(d.positions.size(), c.size());
  const io::Array* theta = d.find("theta");
  ASSERT_NE(theta, nullptr);
  EXPECT_EQ(theta->components, 2);
  EXPECT_NEAR(theta->at(7, 1), p.theta[7].y(), 1e-12);
  ASSERT_NE(d.find("lambda"), nullptr);
  ASSERT_NE(d.find("patch"), nullptr);
  ASSERT_NE(d.find("omega1"), nullptr);
  EXPECT_EQ(d.find("omega1")->components, 3);
  fs::remove(path);
}
