#include "core/common/stage.h"

namespace ps {
namespace {
std::map<std::string, int>& counts() {
  static std::map<std::string, int> c;
  return c;
}
std::uint64_t g_version = 0;
}  // namespace

int stage_count(const std::string& name) {
  auto it = counts().find(name);
  return it == counts().end() ? 0 : it->second;
}
std::map<std::string, int> stage_counts() { return counts(); }
void reset_stage_counts() { counts().clear(); }
void count_stage(const std::string& name) { ++counts()[name]; }
std::uint64_t next_stage_version() { return ++g_version; }

}  // namespace ps
