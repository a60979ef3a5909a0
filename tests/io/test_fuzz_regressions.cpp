// Every input that crashed a reader harness (fuzz/regressions/<harness>/) now reads, or fails with a
// ps::Error; and the defects behind them, each as a case of its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/io/read_points.h"

namespace fs = std::filesystem;

namespace ps::io {

TEST(FuzzRegressions, EveryCrashInputReadsOrIsAClearError) {
  int inputs = 0;
  for (const char* format : {"ply", "off", "obj", "xyz", "vtp"}) {
    const fs::path dir = fs::path(POINTSHELL_SOURCE_DIR) / "fuzz" / "regressions" / (std::string("fuzz_") + format);
    if (!fs::is_directory(dir)) continue;
    const fs::path work = fs::temp_directory_path() / "ps_io_fuzz_regressions";
    fs::create_directories(work);
    for (const auto& e : fs::directory_iterator(dir)) {
      // The reader picks the format by extension: the input under the harness's one.
      const fs::path copy = work / (e.path().stem().string() + "." + format);
      fs::copy_file(e.path(), copy, fs::copy_options::overwrite_existing);
      try {
        const ReadResult r = read_points(copy.string());
        EXPECT_FALSE(r.data.positions.empty());
      } catch (const Error& err) {
        EXPECT_NE(std::string(err.what()).find(copy.string()), std::string::npos) << "the error names the file";
      }
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 2);
}

TEST(FuzzRegressions, ObjFacesWithIndicesOutOfRangeAreIgnored) {
  const std::string p = (fs::temp_directory_path() / "ps_io_obj_faces.obj").string();
  std::ofstream(p) << "# three vertices, faces naming vertex 24 and -7\nv 0 0 0\nv 1 0 0\n  v 0 1 0.5 1.0\n"
                      "vt 0 0\nf 1//1 24//4 3//3\nf -7 2 3\nl 1 99\n";
  const ReadResult r = read_points(p);
  ASSERT_EQ(r.data.positions.size(), 3u);
  EXPECT_EQ(r.data.positions[2], Vec3(0, 1, 0.5));
  EXPECT_TRUE(r.data.normals.empty());
}

TEST(FuzzRegressions, ObjNormalsOnePerVertexAreKept) {
  const std::string p = (fs::temp_directory_path() / "ps_io_obj_normals.obj").string();
  std::ofstream(p) << "v 0 0 0\nvn 0 0 1\nv 1 0 0\nvn 0 1 0\n";
  const ReadResult r = read_points(p);
  ASSERT_EQ(r.data.normals.size(), 2u);
  EXPECT_EQ(r.data.normals[1], Vec3(0, 1, 0));
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 x 0\n";
  try {
    read_points(p);
    ADD_FAILURE() << "a 'v' line with two numbers was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: a 'v' line needs three numbers"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegressions, OffWithAnImpossibleVertexCountIsTruncated) {
  const std::string p = (fs::temp_directory_path() / "ps_io_off_count.off").string();
  std::ofstream(p) << "OFF\n1000000000000000 0 0\n0 0 0\n1 0 0\n";
  try {
    read_points(p);
    ADD_FAILURE() << "read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the header promises 1000000000000000 vertices, the file holds 2"),
              std::string::npos) << e.what();
  }
}

}  // namespace ps::io
