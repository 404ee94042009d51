// The fragments of one work of the two-thread path (renderer/band_renderer.cpp): written by the
// thread that subdivides the patch, then read by the thread that forecasts and stores them.
//
// They are held in blocks of kBlockRoom fragments, which never move, taken from one pool of the
// process's and given back to it when the list is cleared: so the memory of the works' fragments
// is the most ever in flight at once, not the sum of each work's most. A list that grew by
// doubling, each keeping its room, copied its fragments at each step, and in a picture of its own
// (a render on two threads, not a benchmark's loop) held nearly all of the close-up's fragments
// at the end; the copies and the first touches of that memory took half its time
// (docs/benchmarks-log.md, "A work's fragments in blocks from one pool").
//
// The lists are used again and again, so the lines a list is written into were last read by the
// other thread, and each line written the ordinary way is first taken back from that thread's
// cache. On x86-64 a fragment is written with streaming stores, which go to memory without
// reading the line first. On this project's machine that took 5 to 15 % off the two-thread
// pictures in one phase of its load and cost 2 to 10 % in another, most likely as its two
// virtual processors ran apart or shared a cache (docs/benchmarks-log.md, "Fragments written
// past the cache, the hull of the net's points, larger scanned pieces").
// The thread that wrote a list publishes it before handing it over (a Publisher in the scope
// that writes it): streaming stores are ordered only by a fence.
#pragma once

#include <cstddef>
#include <iterator>
#include <vector>

#include "renderer/subdivision.hpp"

namespace fb76 {

class FragmentList {
 public:
  FragmentList() = default;
  FragmentList(FragmentList&& other) noexcept;
  FragmentList& operator=(FragmentList&& other) noexcept;
  FragmentList(const FragmentList&) = delete;
  FragmentList& operator=(const FragmentList&) = delete;

  void push_back(const Fragment& f);
  // Every fragment pushed so far is visible to a thread that acquires the list after this.
  void publish();
  // Whether every fragment pushed has been published: a reader checks it.
  bool published() const { return published_; }
  // Gives the blocks back to the pool.
  void clear() noexcept;
  ~FragmentList() { clear(); }

  static constexpr std::size_t kBlockRoom = 256;  // fragments (44 KiB)

  // Publishes the list when it goes, also when the writing throws.
  class Publisher {
   public:
    explicit Publisher(FragmentList& list) : list_(list) {}
    Publisher(const Publisher&) = delete;
    Publisher& operator=(const Publisher&) = delete;
    ~Publisher() { list_.publish(); }

   private:
    FragmentList& list_;
  };

  // The fragments in the order pushed. A fragment stays where it was written until the list is
  // cleared: the blocks never move.
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Fragment;
    using difference_type = std::ptrdiff_t;
    using pointer = const Fragment*;
    using reference = const Fragment&;
    const_iterator() = default;
    reference operator*() const { return list_->blocks_[block_][at_]; }
    pointer operator->() const { return &**this; }
    const_iterator& operator++() {
      if (++at_ == kBlockRoom && block_ < list_->block_) ++block_, at_ = 0;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator was = *this;
      ++*this;
      return was;
    }
    bool operator==(const const_iterator& o) const { return block_ == o.block_ && at_ == o.at_; }

   private:
    friend class FragmentList;
    const_iterator(const FragmentList* list, std::size_t block, std::size_t at) : list_(list), block_(block), at_(at) {}
    const FragmentList* list_ = nullptr;
    std::size_t block_ = 0, at_ = 0;
  };
  const_iterator begin() const { return {this, 0, 0}; }
  const_iterator end() const { return {this, block_, in_block_}; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return blocks_.size() * kBlockRoom; }  // in fragments

 private:
  std::vector<Fragment*> blocks_;  // the pool's
  std::size_t size_ = 0;
  std::size_t block_ = 0, in_block_ = 0;  // the block being written (none: 0, 0) and its fragments
  bool published_ = true;
};

}  // namespace fb76
