// The fragments of one work of the two-thread path (renderer/band_renderer.cpp): written by the
// thread that subdivides the patch, then read by the thread that forecasts and stores them.
//
// The lists are used again and again, so the lines a list is written into were last read by the
// other thread, and each line written the ordinary way is first taken back from that thread's
// cache. On x86-64 a fragment is written with streaming stores, which go to memory without
// reading the line first. On this project's machine that took 5 to 15 % off the two-thread
// pictures in one phase of its load and cost 2 to 10 % in another, most likely as its two
// virtual processors ran apart or shared a cache (docs/benchmarks.md, 2026-12-24).
// The thread that wrote a list publishes it before handing it over (a Publisher in the scope
// that writes it): streaming stores are ordered only by a fence.
#pragma once

#include <cstddef>
#include <memory>

#include "renderer/subdivision.hpp"

namespace fb76 {

class FragmentList {
 public:
  FragmentList() = default;
  FragmentList(FragmentList&& other) noexcept;
  FragmentList& operator=(FragmentList&& other) noexcept;

  void push_back(const Fragment& f);
  // Every fragment pushed so far is visible to a thread that acquires the list after this.
  void publish();
  // Whether every fragment pushed has been published: a reader checks it.
  bool published() const { return published_; }
  void clear() { size_ = 0; }  // the room is kept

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

  const Fragment* begin() const { return data_.get(); }
  const Fragment* end() const { return data_.get() + size_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }

 private:
  struct Free {
    void operator()(Fragment* p) const;
  };
  void grow();

  std::unique_ptr<Fragment, Free> data_;
  std::size_t size_ = 0, capacity_ = 0;
  bool published_ = true;
};

}  // namespace fb76
