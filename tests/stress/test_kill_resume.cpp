// Crash-safe outputs: a run writing a .pvd series and periodic checkpoints is killed with SIGKILL at random
// moments. Every file it leaves must read back (the series lists only frames that exist and read; the
// checkpoint restores), only hidden temporaries of the atomic writes may be partial, and the run resumed from
// the checkpoint ends on the same bytes as a run never interrupted.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "core/common/log.h"
#include "core/io/pvd.h"
#include "core/io/vtp.h"
#include "core/shell/checkpoint.h"
#include "core/shell/shell.h"
#include "tests/stress/run_pointshell.h"

namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(POINTSHELL_SOURCE_DIR) + "/tests/stress/kill_run.lua";

pid_t start(const fs::path& dir, bool resume) {
  std::vector<std::string> args = {dir.string()};
  if (resume) args.push_back("resume");
  return ps::test::start_pointshell(kScript, args);
}
using ps::test::wait_for;
std::string bytes(const fs::path& p) { return ps::test::file_bytes(p.string()); }

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ps_kill_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Checks every file in dir: hidden temporaries of write_atomically are allowed to be partial; the series and
// its frames, and the checkpoint, must read. Returns the number of frames of the series.
std::size_t check_left_files(const fs::path& dir) {
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') {
      EXPECT_NE(name.find(".tmp"), std::string::npos) << "an unknown hidden file " << name;
      continue;
    }
    const std::string ext = e.path().extension().string();
    if (ext == ".pvd") {
      const auto entries = ps::io::read_pvd(e.path().string());
      frames = entries.size();
      for (const auto& f : entries) EXPECT_FALSE(ps::io::read_vtp(f.file).positions.empty()) << f.file;
    } else if (ext == ".vtp") {
      EXPECT_FALSE(ps::io::read_vtp(e.path().string()).positions.empty()) << name;
    } else if (ext == ".ckpt") {
      EXPECT_NO_THROW(ps::shell::restore_checkpoint(e.path().string())) << name;
    } else {
      ADD_FAILURE() << "an unexpected file " << name;
    }
  }
  return frames;
}

}  // namespace

TEST(KillResume, EveryFileLeftReadsAndTheResumedRunEndsOnTheSameBytes) {
  ps::log::set_level(ps::log::Level::quiet);
  const fs::path ref = fresh("reference");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_for(start(ref, false)), 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string final_bytes = bytes(ref / "final.vtp");
  ASSERT_FALSE(final_bytes.empty());
  EXPECT_EQ(check_left_files(ref), 161u);  // the initial state and 160 frames

  std::mt19937 rng(20061);
  int resumed = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const fs::path dir = fresh("trial" + std::to_string(trial));
    const pid_t pid = start(dir, false);
    // Between 30 % (setup done, frames being written) and 95 % of the uninterrupted run's time.
    const double at = std::uniform_real_distribution<double>(0.3, 0.95)(rng) * seconds;
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    const int status = wait_for(pid);
    const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    const std::size_t frames = check_left_files(dir);
    std::printf("trial %d: killed at %.2f s of %.2f s (%s), %zu frames, checkpoint %s\n", trial, at, seconds,
                killed ? "SIGKILL" : "had ended", frames, fs::exists(dir / "run.ckpt") ? "present" : "none");
    if (!fs::exists(dir / "run.ckpt")) continue;
    ASSERT_EQ(wait_for(start(dir, true)), 0) << "the resumed run failed";
    EXPECT_EQ(bytes(dir / "final.vtp"), final_bytes) << "trial " << trial << ": the resumed run ends elsewhere";
    ++resumed;
  }
  EXPECT_GE(resumed, 2) << "too few kills after the first checkpoint to test resuming";
}
