// renderer/huge_pages.hpp: memory on a huge page's boundary, all of it writable, and on Linux
// with transparent huge pages granted on request, advised as huge pages and backed by them once
// touched (read back from the kernel's own account of the mapping, /proc/self/smaps).
#include "renderer/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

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

std::string first_line(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// The kernel's mode for transparent huge pages: "always", "madvise" or "never" (the word in
// brackets), or "" where it does not say.
std::string huge_page_mode() {
  const std::string line = first_line("/sys/kernel/mm/transparent_hugepage/enabled");
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

// What /proc/self/smaps says of the mapping that holds `at`: its flags (VmFlags), whether the
// kernel may back it by huge pages (THPeligible) and how much of it they back (AnonHugePages,
// KiB). A neighbouring mapping with the same flags may have been merged into it.
struct MappingAccount {
  bool found = false;
  std::string flags;
  int eligible = -1;
  long huge_kib = -1;
};

MappingAccount account_of(const void* at) {
  const auto address = reinterpret_cast<std::uintptr_t>(at);
  std::ifstream smaps("/proc/self/smaps");
  MappingAccount account;
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      if (inside) break;  // past the mapping's own lines
      inside = begin <= address && address < end;
      account.found = account.found || inside;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("AnonHugePages:", 0) == 0) account.huge_kib = std::stol(line.substr(14));
    if (line.rfind("THPeligible:", 0) == 0) account.eligible = std::stoi(line.substr(12));
    if (line.rfind("VmFlags:", 0) == 0) account.flags = line.substr(8) + " ";
  }
  return account;
}

// The advice is certain to be taken (the mapping is flagged and eligible); whether a huge page
// is then free to back it depends on the machine's memory at the time, so its absence skips.
TEST(HugePages, TheMemoryIsAdvisedAsHugePagesAndBackedByThemWhereTheKernelGrantsThem) {
#if !defined(__linux__)
  GTEST_SKIP() << "transparent huge pages are Linux's";
#endif
  const std::string mode = huge_page_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "the kernel grants no huge pages here (" << mode << ")";
  if (first_line("/sys/kernel/mm/transparent_hugepage/hpage_pmd_size") != std::to_string(kHugePageBytes))
    GTEST_SKIP() << "this kernel's huge pages are not " << kHugePageBytes << " bytes";
  auto* p = static_cast<unsigned char*>(take_huge_pages(kHugePageBytes));
  std::memset(p, 1, kHugePageBytes);
  const MappingAccount account = account_of(p);
  ASSERT_TRUE(account.found) << "no mapping in /proc/self/smaps holds the memory";
  EXPECT_NE(account.flags.find(" hg "), std::string::npos) << "not advised as huge pages: VmFlags" << account.flags;
  EXPECT_EQ(account.eligible, 1) << "THPeligible";
  if (account.huge_kib == 0) GTEST_SKIP() << "advised, but no huge page was free to back it";
  EXPECT_GE(account.huge_kib, static_cast<long>(kHugePageBytes / 1024)) << "KiB of huge pages in its mapping";
}

}  // namespace
}  // namespace fb76
