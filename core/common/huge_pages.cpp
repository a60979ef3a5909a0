#include "core/common/huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace ps {

void enable_huge_pages(char** argv) {
  if (std::getenv("POINTSHELL_NO_HUGE_PAGES")) return;
  const char* current = std::getenv("GLIBC_TUNABLES");
  std::string tunables = current ? current : "";
  // Already set (by us or by the user, to either value): never re-execute twice.
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  if (!tunables.empty()) tunables += ':';
  tunables += "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed (no /proc, say): carry on with ordinary pages; the variable stays set, which only
  // stops a later attempt.
}

}  // namespace ps
