#pragma once
// How many threads a parallel loop over `work` items uses: one below `min_work` (threads cost more than
// they save), else the cores, at most `cap`. The environment variable POINTSHELL_THREADS (a positive
// integer) replaces the core count: results never depend on it (every parallel loop writes disjoint rows
// in a fixed order), and the determinism tests check that with 1 and 2.
#include <cstddef>

namespace ps {

unsigned worker_threads(std::size_t work, std::size_t min_work, unsigned cap);

}  // namespace ps
