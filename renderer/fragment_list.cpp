#include "renderer/fragment_list.hpp"

#include <cstring>
#include <mutex>
#include <new>
#include <type_traits>
#include <utility>

#include "renderer/huge_pages.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fb76 {
namespace {

// The blocks start on a cache line, so a fragment (a whole number of 16-byte vectors) starts on
// a vector's boundary, as a streaming store needs.
constexpr std::align_val_t kAlignment{64};

static_assert(std::is_trivially_copyable_v<Fragment> && std::is_trivially_destructible_v<Fragment>,
              "fragments are copied as bytes");
static_assert(sizeof(Fragment) % 16 == 0, "a fragment is a whole number of 16-byte vectors");

void write(Fragment* to, const Fragment& f) {
#if defined(__SSE2__)
  auto* out = reinterpret_cast<__m128i*>(to);
  const auto* in = reinterpret_cast<const __m128i*>(&f);
  for (std::size_t k = 0; k < sizeof(Fragment) / 16; ++k) _mm_stream_si128(out + k, _mm_loadu_si128(in + k));
#else
  std::memcpy(to, &f, sizeof f);
#endif
}

// Under AddressSanitizer each block is an allocation of its own, with the sanitizer's guards
// about it; elsewhere the blocks are carved from huge pages (renderer/huge_pages.hpp).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kBlocksApart = true;
#elif defined(__has_feature)
constexpr bool kBlocksApart = __has_feature(address_sanitizer);
#else
constexpr bool kBlocksApart = false;
#endif

// The blocks no list holds, for the next to take (the last given back first), kept for the
// process's life: a later picture on two threads takes again the blocks the earlier ones left,
// and new ones only beyond the most that were ever in flight at once. New blocks come a huge
// page's worth at a time: where the kernel grants huge pages, their first touches fault in 2 MiB
// at once.
class BlockPool {
 public:
  Fragment* take() {
    const std::lock_guard lock(mutex_);
    if (free_.empty()) add_blocks();
    Fragment* block = free_.back();
    free_.pop_back();
    return block;
  }
  // Never throws (a list's destructor gives its blocks back): the pool has room for every block
  // it ever made (add_blocks), so taking them back allocates nothing.
  void give_back(std::vector<Fragment*>& blocks) noexcept {
    const std::lock_guard lock(mutex_);
    free_.insert(free_.end(), blocks.rbegin(), blocks.rend());
    blocks.clear();
  }

 private:
  static constexpr std::size_t kBlockBytes = FragmentList::kBlockRoom * sizeof(Fragment);
  static constexpr std::size_t kPageBlocks = kHugePageBytes / kBlockBytes;
  static_assert(kPageBlocks >= 1 && kBlockBytes % static_cast<std::size_t>(kAlignment) == 0);

  // New blocks, the first of them to be taken first. Where it throws, nothing has changed.
  void add_blocks() {
    const std::size_t n = kBlocksApart ? 1 : kPageBlocks;
    free_.reserve(made_ + n);
    char* const first = kBlocksApart ? static_cast<char*>(::operator new(kBlockBytes, kAlignment))
                                     : static_cast<char*>(take_huge_pages(kHugePageBytes));
    for (std::size_t k = n; k-- > 0;) free_.push_back(reinterpret_cast<Fragment*>(first + k * kBlockBytes));
    made_ += n;
  }

  std::mutex mutex_;
  std::vector<Fragment*> free_;
  std::size_t made_ = 0;  // blocks made: free_ has room for them all
};

// Never destroyed (its blocks are the system's again when the process ends): a list that still
// holds blocks when the statics go, one of a thread that outlives them, gives them back safely.
BlockPool& pool() {
  static BlockPool& blocks = *new BlockPool;
  return blocks;
}

}  // namespace

FragmentList::FragmentList(FragmentList&& other) noexcept
    : blocks_(std::move(other.blocks_)), size_(std::exchange(other.size_, 0)),
      block_(std::exchange(other.block_, 0)), in_block_(std::exchange(other.in_block_, 0)),
      published_(std::exchange(other.published_, true)) {
  other.blocks_.clear();
}

FragmentList& FragmentList::operator=(FragmentList&& other) noexcept {
  if (this == &other) return *this;
  clear();
  blocks_ = std::move(other.blocks_);
  other.blocks_.clear();
  size_ = std::exchange(other.size_, 0), block_ = std::exchange(other.block_, 0);
  in_block_ = std::exchange(other.in_block_, 0), published_ = std::exchange(other.published_, true);
  return *this;
}

void FragmentList::clear() noexcept {
  if (!blocks_.empty()) pool().give_back(blocks_);
  size_ = 0, block_ = 0, in_block_ = 0;
}

void FragmentList::push_back(const Fragment& f) {
  if (blocks_.empty() || in_block_ == kBlockRoom) {
    blocks_.reserve(blocks_.size() + 1);  // so that a block taken is never lost to a throw
    const bool first = blocks_.empty();
    blocks_.push_back(pool().take());
    if (!first) ++block_, in_block_ = 0;
  }
  write(blocks_[block_] + in_block_, f);
  ++in_block_, ++size_;
  published_ = false;
}

void FragmentList::publish() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
  published_ = true;
}

}  // namespace fb76
