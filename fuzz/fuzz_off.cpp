// libFuzzer harness of the .off reader (fuzz/README.md).
#include "fuzz/reader_harness.h"

POINTSHELL_READER_FUZZER("off")
