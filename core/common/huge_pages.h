#pragma once
// Transparent huge pages for the heap (a process-level performance setting, not numerics).
//
// On the virtual machines this tool is benchmarked on, the first touch of a fresh 4 KiB page costs
// 10–40 µs (a 64 MiB memset: 0.46–0.66 s), so large, short-lived buffers — a 200,000-point render's
// splat arrays and GL buffers, a parameterization's sparse factors — pay more for page faults than for
// their arithmetic. glibc >= 2.35 can back malloc's large chunks with transparent huge pages
// (tunable glibc.malloc.hugetlb=1: madvise(MADV_HUGEPAGE), 2 MiB pages), but reads its tunables only at
// process start, so the program re-executes itself once with the tunable set. Measured (2 cores,
// load 10, docs/BENCHMARKS.md "Rendering"): first 200,000-point 1920×1080 image 6.8 s → 3.3–4.3 s.
namespace ps {

// Call first thing in main(). If GLIBC_TUNABLES has no glibc.malloc.hugetlb setting and
// POINTSHELL_NO_HUGE_PAGES is unset, re-executes /proc/self/exe with the same arguments and
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 appended; returns normally when nothing is to be done or the
// re-execution is impossible (the program then runs with ordinary pages).
void enable_huge_pages(char** argv);

}  // namespace ps
