// Freed memory is kept for reuse: after keep_freed_memory(), a picture's worth of large blocks
// allocated, written and freed again and again faults in no fresh pages after the first time.
// And the process's peak resident memory grows by what it writes.
#include "emu/host_memory.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "support/sanitized.hpp"

namespace fb76 {
namespace {

constexpr bool kSanitizerAllocator = test::kSanitized;

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// A picture's large blocks, held together and freed together: the film's two planes, the
// memory, and a band's lists. Every page of each is written.
void one_picture() {
  std::vector<std::unique_ptr<std::uint8_t[]>> blocks;
  for (const std::size_t kib : {512, 512, 256, 384, 768}) {
    const std::size_t bytes = kib << 10;
    blocks.emplace_back(new std::uint8_t[bytes]);
    for (std::size_t at = 0; at < bytes; at += 4096) blocks.back()[at] = static_cast<std::uint8_t>(at >> 12);
  }
  volatile std::uint8_t seen = blocks[2][4096];
  (void)seen;
}

TEST(HostMemory, PicturesAfterTheFirstFaultInNoFreshPages) {
  if (kSanitizerAllocator) GTEST_SKIP() << "a sanitizer's allocator keeps its own freed memory";
#if !defined(__GLIBC__)
  GTEST_SKIP() << "not glibc";
#endif
  ASSERT_TRUE(keep_freed_memory());
  one_picture();
  const long before = minor_faults();
  for (int picture = 0; picture < 20; ++picture) one_picture();
  // Without it, glibc gives the freed heap top back: 600 fresh pages a picture, 12,000 in all.
  EXPECT_LT(minor_faults() - before, 100);
}

// What the process holds resident and then writes on top of it is held at once: the peak is at
// least their sum, however high earlier tests of the process took it.
TEST(HostMemory, ThePeakHoldsWhatWasResidentAndWhatWasWrittenOnTop) {
  const long resident = process_status_kib("VmRSS");
  if (peak_resident_kib() < 0 || resident < 0) GTEST_SKIP() << "the host does not say (no /proc/self/status)";
  constexpr std::size_t kMore = std::size_t{64} << 20;
  const std::unique_ptr<std::uint8_t[]> block(new std::uint8_t[kMore]);
  for (std::size_t at = 0; at < kMore; at += 4096) block[at] = static_cast<std::uint8_t>(at >> 12);
  volatile std::uint8_t seen = block[kMore / 2];
  (void)seen;
  // Less a MiB: the allocator may hand back some of what it held before.
  EXPECT_GE(peak_resident_kib(), resident + static_cast<long>(kMore >> 10) - 1024) << "KiB";
}

}  // namespace
}  // namespace fb76
