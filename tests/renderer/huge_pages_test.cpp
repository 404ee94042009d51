// renderer/huge_pages.hpp: memory on a huge page's boundary, all of it writable, and on Linux
// with transparent huge pages granted on request, backed by huge pages once touched (read back
// from the kernel's own account of the mapping, /proc/self/smaps).
#include "renderer/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "support/sanitized.hpp"

namespace fb76 {
namespace {

TEST(HugePages, TheMemoryStartsOnAHugePageAndIsAllWritable) {
  auto* p = static_cast<unsigned char*>(take_huge_pages(2 * kHugePageBytes));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kHugePageBytes, 0u);
  std::memset(p, 0x5a, 2 * kHugePageBytes);
  EXPECT_EQ(p[0], 0x5a);
  EXPECT_EQ(p[2 * kHugePageBytes - 1], 0x5a);
}

TEST(HugePages, ASizeThatIsNotWholePagesIsRefused) {
  EXPECT_THROW(take_huge_pages(0), std::bad_alloc);
  EXPECT_THROW(take_huge_pages(kHugePageBytes + 4096), std::bad_alloc);
}

// The kernel's mode for transparent huge pages: "always", "madvise" or "never" (the word in
// brackets), or "" where it does not say.
std::string huge_page_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

// AnonHugePages of the mapping that holds `at`, in KiB (-1 where smaps does not list it).
long huge_kib_at(const void* at) {
  const auto address = reinterpret_cast<std::uintptr_t>(at);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= address && address < end;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
  }
  return -1;
}

TEST(HugePages, TouchedMemoryIsBackedByHugePagesWhereTheKernelGrantsThem) {
#if !defined(__linux__)
  GTEST_SKIP() << "transparent huge pages are Linux's";
#endif
  if (test::kSanitized) GTEST_SKIP() << "a sanitizer's allocator and shadow change the mappings";
  const std::string mode = huge_page_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "the kernel grants no huge pages here (" << mode << ")";
  auto* p = static_cast<unsigned char*>(take_huge_pages(kHugePageBytes));
  std::memset(p, 1, kHugePageBytes);
  EXPECT_EQ(huge_kib_at(p), static_cast<long>(kHugePageBytes / 1024)) << "KiB of huge pages in its mapping";
}

}  // namespace
}  // namespace fb76
