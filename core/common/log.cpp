#include "core/common/log.h"

#include <cstdio>

namespace ps::log {
namespace {
Level g_level = Level::normal;
}

void set_level(Level level) { g_level = level; }
Level level() { return g_level; }

void info(const std::string& message) {
  if (g_level >= Level::normal) std::fprintf(stderr, "pointshell: %s\n", message.c_str());
}
void detail(const std::string& message) {
  if (g_level >= Level::verbose) std::fprintf(stderr, "pointshell: %s\n", message.c_str());
}
void warn(const std::string& message) {
  if (g_level >= Level::normal) std::fprintf(stderr, "pointshell: warning: %s\n", message.c_str());
}

double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

ScopedTimer::ScopedTimer(std::string name, Level report_at)
    : name_(std::move(name)), report_at_(report_at), start_(now()) {}

double ScopedTimer::seconds() const { return now() - start_; }

ScopedTimer::~ScopedTimer() {
  if (g_level < report_at_) return;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f s", seconds());
  std::string line = name_ + ": " + buf;
  if (!extra_.empty()) line += " (" + extra_ + ")";
  std::fprintf(stderr, "pointshell: %s\n", line.c_str());
}

}  // namespace ps::log
