#include "renderer/huge_pages.hpp"

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fb76 {

void* take_huge_pages(std::size_t bytes) {
  if (bytes == 0 || bytes % kHugePageBytes != 0) throw std::bad_alloc();
#if defined(__linux__)
  // Mapped one huge page larger, so that a boundary falls within; the ends beyond are unmapped.
  const std::size_t mapped = bytes + kHugePageBytes;
  void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t begin = (at + kHugePageBytes - 1) & ~(std::uintptr_t{kHugePageBytes} - 1);
  const std::uintptr_t end = begin + bytes, mapped_end = at + mapped;
  if (begin > at) munmap(p, begin - at);
  if (mapped_end > end) munmap(reinterpret_cast<void*>(end), mapped_end - end);
  // Advice only: where it is refused the pages are ordinary ones.
  madvise(reinterpret_cast<void*>(begin), bytes, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(begin);
#else
  return ::operator new(bytes, std::align_val_t{kHugePageBytes});
#endif
}

}  // namespace fb76
