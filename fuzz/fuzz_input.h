#pragma once
// What every harness shares: the fuzz input as a file (the readers take paths), one per process, and the
// rule that a bad input may only end in a ps::Error. Any other exception escapes to libFuzzer, which reports
// it as a crash, like a sanitizer report or a signal.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::fuzz {

// The directory of the inputs' files: $TMPDIR, else /dev/shm (memory: twice the executions per second of
// /tmp on a disk), else /tmp.
inline std::string input_dir() {
  const char* dir = std::getenv("TMPDIR");
  if (dir && *dir) return dir;
  return access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
}

// A file in input_dir() named for this process, ending in `.ext`, holding the bytes.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path = input_dir() + "/pointshell-fuzz-" + std::to_string(getpid()) + "." + ext;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// Runs f; a ps::Error is the expected outcome of bad input.
template <class F>
int expect_clean(F&& f) {
  static const bool quiet = (log::set_level(log::Level::quiet), true);
  (void)quiet;
  try {
    f();
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace ps::fuzz
