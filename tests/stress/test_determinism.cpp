// Determinism: the same run gives the same output bytes twice and with 1 or 2 threads (POINTSHELL_THREADS),
// for the parameterization, the shell and fracture (their .vtp exports). The parameterization cache and
// checkpoints are left out: they store the stages' run times (Param:info().stages).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/stress/run_pointshell.h"

namespace fs = std::filesystem;

TEST(Determinism, SameBytesAcrossRunsAndThreadCounts) {
  const std::string script = std::string(POINTSHELL_SOURCE_DIR) + "/tests/stress/determinism_run.lua";
  const fs::path root = fs::temp_directory_path() / ("ps_determinism_" + std::to_string(getpid()));
  const char* outputs[] = {"param.vtp", "shell.vtp", "fracture.vtp"};
  std::vector<std::string> reference;
  int run = 0;
  for (const char* threads : {"1", "2", "2"}) {
    const fs::path dir = root / ("run" + std::to_string(run++));
    fs::create_directories(dir);
    ASSERT_EQ(ps::test::wait_for(ps::test::start_pointshell(script, {dir.string()},
                                                            {std::string("POINTSHELL_THREADS=") + threads})),
              0);
    for (std::size_t k = 0; k < std::size(outputs); ++k) {
      const std::string b = ps::test::file_bytes((dir / outputs[k]).string());
      ASSERT_FALSE(b.empty()) << outputs[k];
      if (reference.size() <= k)
        reference.push_back(b);
      else
        EXPECT_TRUE(b == reference[k]) << outputs[k] << " differs in run " << run << " (" << threads << " threads)";
    }
  }
  fs::remove_all(root);
}
