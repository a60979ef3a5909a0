#pragma once
// One reader harness: the input saved with the reader's extension and loaded by ps::io::read_points.
#include "core/io/read_points.h"
#include "fuzz/fuzz_input.h"

#define POINTSHELL_READER_FUZZER(EXT)                                                     \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {     \
    const std::string path = ps::fuzz::write_input(data, size, EXT);                      \
    return ps::fuzz::expect_clean([&] { ps::io::read_points(path); });                    \
  }
