// libFuzzer harness of the parameterization cache reader (ps.load_param; fuzz/README.md). The cache belongs
// to one cloud (its fingerprint): the plate the seeds were computed on, ps.shapes.plate{n = 300, seed = 1}
// (fuzz/make_seeds.lua), so that inputs get past the fingerprint check into the fields.
#include "core/param/param_file.h"
#include "core/pointcloud/shapes.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ps::pointcloud::Cloud plate = ps::pointcloud::shapes::plate(1.0, 1.0, {300, 1});
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  return ps::fuzz::expect_clean([&] { ps::param::param_from_bytes(bytes, plate, "fuzz input"); });
}
