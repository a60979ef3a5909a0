// libFuzzer harness of the .xyz / .pts reader (one parser; fuzz/README.md).
#include "fuzz/reader_harness.h"

POINTSHELL_READER_FUZZER("xyz")
