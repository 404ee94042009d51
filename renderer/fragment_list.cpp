#include "renderer/fragment_list.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fb76 {
namespace {

// The lists start on a cache line, so a fragment (a whole number of 16-byte vectors) starts on
// a vector's boundary, as a streaming store needs.
constexpr std::align_val_t kAlignment{64};
constexpr std::size_t kFirstRoom = 256;  // fragments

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

}  // namespace

void FragmentList::Free::operator()(Fragment* p) const { ::operator delete(p, kAlignment); }

FragmentList::FragmentList(FragmentList&& other) noexcept
    : data_(std::move(other.data_)), size_(std::exchange(other.size_, 0)),
      capacity_(std::exchange(other.capacity_, 0)), published_(std::exchange(other.published_, true)) {}

FragmentList& FragmentList::operator=(FragmentList&& other) noexcept {
  data_ = std::move(other.data_);
  size_ = std::exchange(other.size_, 0), capacity_ = std::exchange(other.capacity_, 0);
  published_ = std::exchange(other.published_, true);
  return *this;
}

void FragmentList::push_back(const Fragment& f) {
  if (size_ == capacity_) grow();
  write(data_.get() + size_, f);
  ++size_;
  published_ = false;
}

void FragmentList::publish() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
  published_ = true;
}

void FragmentList::grow() {
  const std::size_t room = std::max(kFirstRoom, 2 * capacity_);
  std::unique_ptr<Fragment, Free> more(static_cast<Fragment*>(::operator new(room * sizeof(Fragment), kAlignment)));
  if (size_ > 0) std::memcpy(more.get(), data_.get(), size_ * sizeof(Fragment));
  data_ = std::move(more);
  capacity_ = room;
}

}  // namespace fb76
