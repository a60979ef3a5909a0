// libFuzzer harness of the .vtp reader (fuzz/README.md).
#include "fuzz/reader_harness.h"

POINTSHELL_READER_FUZZER("vtp")
