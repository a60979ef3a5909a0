#include "core/common/threads.h"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace ps {

unsigned worker_threads(std::size_t work, std::size_t min_work, unsigned cap) {
  if (work < min_work) return 1;
  unsigned cores = std::thread::hardware_concurrency();
  if (const char* env = std::getenv("POINTSHELL_THREADS")) {
    const long v = std::strtol(env, nullptr, 10);
    if (v > 0) cores = unsigned(std::min<long>(v, 1024));
  }
  return std::max(1u, std::min(cap, cores));
}

}  // namespace ps
