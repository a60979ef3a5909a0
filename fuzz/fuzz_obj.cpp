// libFuzzer harness of the .obj reader (fuzz/README.md).
#include "fuzz/reader_harness.h"

POINTSHELL_READER_FUZZER("obj")
