// Memory taken in whole huge pages where the system gives them for the asking: Linux's
// transparent huge pages of 2 MiB (x86-64's), which this project's machines grant to a mapping
// that asks (their "madvise" mode). The first touch of 2 MiB is then one page fault, not 512.
// Elsewhere the same sizes and alignment in ordinary pages. For buffers that are filled soon
// after they are taken and kept for the process's life: the fragment lists' blocks
// (renderer/fragment_list.cpp), whose faults were about a third of a render of its own on two
// threads (docs/benchmarks-log.md, "A work's blocks in huge pages").
#pragma once

#include <cstddef>

namespace fb76 {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// `bytes` (a whole number of kHugePageBytes) starting on a huge page's boundary, never
// given back. Elsewhere than on Linux, or where huge pages are not granted, the same memory in
// ordinary pages. Throws std::bad_alloc when there is none, or when `bytes` is not whole huge
// pages.
void* take_huge_pages(std::size_t bytes);

}  // namespace fb76
