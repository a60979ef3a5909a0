#pragma once
// A progress line for long loops, drawn on stderr only when it is a terminal (never in logs or CI),
// redrawn at most ten times a second, erased when done.
#include <cstddef>
#include <string>

namespace ps {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  void update(std::size_t done);
  void finish();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

 private:
  std::string label_;
  std::size_t total_;
  bool active_;
  double last_draw_ = 0;
};

// Whether progress lines are drawn (stderr is a terminal and the level is not quiet).
bool progress_enabled();

}  // namespace ps
