// libFuzzer harness of the checkpoint reader (ps.restore(path); fuzz/README.md). The input is a checkpoint's
// body (its sections); the harness adds the header and the checksum, which a mutated body would otherwise
// fail at once, so that the fuzzer reaches the section readers: the cloud, the parameterization, the
// options, the quadtree, the setup calls, the state and fracture's cracks.
#include <cstring>

#include "core/fracture/fracture.h"
#include "core/shell/checkpoint.h"
#include "core/shell/shell.h"
#include "fuzz/fuzz_input.h"

namespace {

// The file layout of core/shell/checkpoint.h: magic, u32 version, u64 body size, body, u64 FNV-1a, magic.
std::string checkpoint_file(const std::uint8_t* body, std::size_t n) {
  static const std::string magic = "pointshell-checkpoint\n";
  std::uint64_t hash = 14695981039346656037ULL;
  for (std::size_t i = 0; i < n; ++i) hash = (hash ^ body[i]) * 1099511628211ULL;
  const std::uint32_t version = ps::shell::kCheckpointVersion;
  const std::uint64_t size = n;
  std::string f = magic;
  f.append(reinterpret_cast<const char*>(&version), 4).append(reinterpret_cast<const char*>(&size), 8);
  f.append(reinterpret_cast<const char*>(body), n).append(reinterpret_cast<const char*>(&hash), 8);
  return f + magic;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool registered = (ps::fracture::register_checkpoint_reader(), true);
  (void)registered;
  const std::string file = checkpoint_file(data, size);
  const std::string path =
      ps::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(file.data()), file.size(), "ckpt");
  return ps::fuzz::expect_clean([&] { ps::shell::restore_checkpoint(path); });
}
