// libFuzzer harness of the .ply reader, ascii and binary: the corpus holds both (fuzz/README.md).
#include "fuzz/reader_harness.h"

POINTSHELL_READER_FUZZER("ply")
