#pragma once
// Console reporting: verbosity, one timed line per stage, and a terminal-only progress line.
// Everything goes to stderr so that scripts can print results on stdout.
#include <chrono>
#include <string>

namespace ps::log {

enum class Level { quiet = 0, normal = 1, verbose = 2 };

void set_level(Level level);
Level level();

// A line at normal level ("pointshell: ..."); silenced by --quiet.
void info(const std::string& message);
// A line only with --verbose.
void detail(const std::string& message);
// Always printed (unless quiet): warnings about input that was repaired, e.g. merged duplicates.
void warn(const std::string& message);

// Seconds since an arbitrary epoch, monotonic.
double now();

// Measures a scope and reports "<name>: <seconds> s [<extra>]" when it ends: at normal level for
// stages the user asked for by name (long ones), at verbose level for everything else.
class ScopedTimer {
 public:
  explicit ScopedTimer(std::string name, Level report_at = Level::verbose);
  ~ScopedTimer();
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  double seconds() const;
  void set_extra(std::string extra) { extra_ = std::move(extra); }

 private:
  std::string name_, extra_;
  Level report_at_;
  double start_;
};

}  // namespace ps::log
