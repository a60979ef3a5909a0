#include "core/common/progress.h"

#include <unistd.h>

#include <cstdio>

#include "core/common/log.h"

namespace ps {

bool progress_enabled() { return isatty(STDERR_FILENO) && log::level() != log::Level::quiet; }

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), active_(progress_enabled()) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
  if (!active_) return;
  double t = log::now();
  if (t - last_draw_ < 0.1 && done < total_) return;
  last_draw_ = t;
  double pct = total_ ? 100.0 * double(done) / double(total_) : 100.0;
  std::fprintf(stderr, "\r%s: %zu/%zu (%.0f%%)", label_.c_str(), done, total_, pct);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!active_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  active_ = false;
}

}  // namespace ps
