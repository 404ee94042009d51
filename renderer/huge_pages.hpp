// Memory taken in whole huge pages (2 MiB on x86-64) where the system gives them for the asking:
// Linux's transparent huge pages, which this project's machines grant to a mapping that asks
// (their "madvise" mode). The first touch of 2 MiB is then one page fault, not 512. For buffers
// that are filled soon after they are taken and kept for the process's life: the fragment lists'
// blocks (renderer/fragment_list.cpp), whose faults were about a third of a render of its own
// on two threads (docs/benchmarks.md, 2026-12-24).
#pragma once

#include <cstddef>

namespace fb76 {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// `bytes` (a whole number of kHugePageBytes) starting on a huge page's boundary, never
// given back. Elsewhere than on Linux, or where huge pages are not granted, the same memory in
// ordinary pages. Throws std::bad_alloc when there is none.
void* take_huge_pages(std::size_t bytes);

}  // namespace fb76
