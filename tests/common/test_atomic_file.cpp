// Outputs are atomic: a failed write leaves an existing file intact and no temporary behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fs = std::filesystem;

namespace ps {

static std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicFile, WritesAndCreatesDirectories) {
  fs::path dir = fs::temp_directory_path() / "ps_atomic_test" / "sub";
  fs::remove_all(dir.parent_path());
  write_text_atomically((dir / "a.txt").string(), "hello");
  EXPECT_EQ(slurp((dir / "a.txt").string()), "hello");
}

TEST(AtomicFile, FailureKeepsOldFileAndLeavesNoTemporary) {
  fs::path dir = fs::temp_directory_path() / "ps_atomic_test2";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string path = (dir / "b.vtp").string();
  write_text_atomically(path, "old");
  EXPECT_THROW(write_atomically(path,
                                [](const std::string& tmp) {
                                  std::ofstream(tmp) << "half";
                                  throw Error("disk on fire");
                                }),
               Error);
  EXPECT_EQ(slurp(path), "old");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 1);
  // A writer that produces nothing is a failure too.
  EXPECT_THROW(write_atomically(path, [](const std::string&) {}), Error);
  EXPECT_EQ(slurp(path), "old");
}

TEST(AtomicFile, Extension) {
  EXPECT_EQ(file_extension("a/b/C.PLY"), "ply");
  EXPECT_EQ(file_extension("noext"), "");
  EXPECT_EQ(file_extension("x.tar.gz"), "gz");
}

}  // namespace ps
