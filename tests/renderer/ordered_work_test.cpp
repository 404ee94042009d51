// Work made on several threads and used in order on the calling one (renderer/ordered_work.hpp):
// every work used once, in order, on the caller, with what was made for it; never more than
// kWorksAheadPerThread x threads made ahead of the one in use; what make throws thrown where
// that work is reached.
#include "renderer/ordered_work.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fb76 {
namespace {

struct Square {
  std::size_t of = 0, value = 0;
  void reset() { of = value = 0; }
};

TEST(OrderedWork, EachWorkIsUsedOnceInOrderOnTheCallerWithWhatWasMadeForIt) {
  for (unsigned threads : {1u, 2u, 3u, 8u})
    for (std::size_t count : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<std::unique_ptr<Square>> spare;
      std::vector<std::size_t> used;
      std::atomic<std::size_t> made{0};
      std::size_t most_ahead = 0;
      const std::thread::id caller = std::this_thread::get_id();
      make_in_parallel_use_in_order<Square>(
          count, threads,
          [&](std::size_t i, Square& w) {
            w.of = i, w.value = i * i;
            ++made;
          },
          [&](std::size_t i, std::unique_ptr<Square>& w, const auto&) {
            EXPECT_EQ(std::this_thread::get_id(), caller);
            EXPECT_EQ(w->of, i);
            EXPECT_EQ(w->value, i * i);
            most_ahead = std::max(most_ahead, made.load() - used.size());
            used.push_back(i);
          },
          spare);
      ASSERT_EQ(used.size(), count) << threads << " threads";
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(used[i], i);
      EXPECT_LE(most_ahead, kWorksAheadPerThread * threads + 1) << threads << " threads, " << count << " works";
      EXPECT_LE(spare.size(), kWorksAheadPerThread * threads + 2) << "the works are handed back and made again";
    }
}

// The helpers slow, the caller quick: while it waits for work i, which a helper is making, the
// caller makes the later works itself (all but the few the helpers hold), never further ahead of
// the one it needs than the kWorksAheadPerThread x threads bound.
TEST(OrderedWork, TheCallerMakesLaterWorksWhileItsOwnIsMade) {
  constexpr std::size_t kCount = 60;
  for (unsigned threads : {2u, 3u}) {
    std::vector<std::unique_ptr<Square>> spare;
    std::size_t used = 0;  // the caller's own count
    std::size_t farthest = 0, by_caller = 0;
    const std::thread::id caller = std::this_thread::get_id();
    make_in_parallel_use_in_order<Square>(
        kCount, threads,
        [&](std::size_t i, Square& w) {
          w.of = i;
          if (std::this_thread::get_id() != caller) {
            std::this_thread::sleep_for(std::chrono::microseconds(500));
            return;
          }
          ++by_caller;
          farthest = std::max(farthest, i - used);
        },
        [&](std::size_t, std::unique_ptr<Square>&, const auto&) { ++used; }, spare);
    EXPECT_GT(3 * by_caller, 2 * kCount) << threads << " threads";
    EXPECT_LT(farthest, kWorksAheadPerThread * threads) << threads << " threads";
  }
}

TEST(OrderedWork, WhatMakeThrowsIsThrownWhereTheCallerReachesThatWork) {
  for (unsigned threads : {1u, 2u, 4u}) {
    std::vector<std::unique_ptr<Square>> spare;
    std::vector<std::size_t> used;
    EXPECT_THROW(make_in_parallel_use_in_order<Square>(
                     30, threads,
                     [](std::size_t i, Square& w) {
                       if (i == 12) throw std::runtime_error("work 12");
                       w.of = i;
                     },
                     [&](std::size_t i, std::unique_ptr<Square>&, const auto&) { used.push_back(i); }, spare),
                 std::runtime_error);
    ASSERT_EQ(used.size(), 12u) << threads << " threads: the works before it are used";
  }
}

// A job the caller shares out while it uses a work (crew.for_each, as the band renderer shades
// a round): every item runs once, the helpers take items too (here the first items wait until
// two threads are in the job at once, so one thread alone would time out), also with the last work,
// and what an item throws comes out of for_each once all are done.
TEST(OrderedWork, AJobSharedOutRunsEachItemOnceOnSeveralThreads) {
  constexpr std::size_t kCount = 7, kItems = 40;
  for (unsigned threads : {2u, 3u}) {
    std::vector<std::unique_ptr<Square>> spare;
    std::size_t jobs = 0, met_in_all = 0;
    make_in_parallel_use_in_order<Square>(
        kCount, threads, [](std::size_t i, Square& w) { w.of = i; },
        [&](std::size_t i, std::unique_ptr<Square>&, const auto& crew) {
          if (i % 2 == 0 && i + 1 != kCount) return;  // the odd works and the last one
          std::vector<std::atomic<int>> runs(kItems);
          std::atomic<int> inside{0};
          std::atomic<bool> met{false};
          crew.for_each(kItems, [&](std::size_t k) {
            ++runs[k];
            ++inside;
            const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
            while (k < 4 && !met && inside < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
            met = met || inside >= 2;
            --inside;
          });
          for (std::size_t k = 0; k < kItems; ++k) EXPECT_EQ(runs[k].load(), 1) << "item " << k;
          met_in_all += met ? 1 : 0;
          ++jobs;
          EXPECT_THROW(crew.for_each(kItems, [](std::size_t k) {
            if (k == 7) throw std::runtime_error("item 7");
          }), std::runtime_error);
        },
        spare);
    EXPECT_EQ(jobs, kCount / 2 + 1) << threads << " threads";
    EXPECT_EQ(met_in_all, jobs) << threads << " threads: a helper took part in every job";
  }
}

// A work handed back is reset at once (what it holds for others goes back then), and made
// again later from the spare ones. (On one thread, so that no helper takes it up meanwhile.)
TEST(OrderedWork, AWorkHandedBackIsResetThen) {
  std::vector<std::unique_ptr<Square>> spare;
  std::size_t checked = 0;
  make_in_parallel_use_in_order<Square>(
      5, 1, [](std::size_t i, Square& w) { w.of = i + 1, w.value = 1; },
      [&](std::size_t, std::unique_ptr<Square>& w, const auto& crew) {
        Square* handed = w.get();
        crew(std::move(w));
        EXPECT_EQ(handed->of, 0u);
        EXPECT_EQ(handed->value, 0u);
        ++checked;
      },
      spare);
  EXPECT_EQ(checked, 5u);
}

// The helpers are the calling thread's, kept from call to call (renderer/helper_threads.hpp); a
// call made while they are busy, from a work's use, has helpers of its own. Both run through.
TEST(OrderedWork, ACallFromWithinAnotherHasHelpersOfItsOwn) {
  std::vector<std::unique_ptr<Square>> outer_spare, inner_spare;
  std::vector<std::size_t> outer, inner;
  make_in_parallel_use_in_order<Square>(
      4, 2, [](std::size_t i, Square& w) { w.of = i; },
      [&](std::size_t i, std::unique_ptr<Square>& w, const auto&) {
        EXPECT_EQ(w->of, i);
        outer.push_back(i);
        make_in_parallel_use_in_order<Square>(
            3, 2, [](std::size_t k, Square& v) { v.of = k, v.value = 10 * k; },
            [&](std::size_t k, std::unique_ptr<Square>& v, const auto&) {
              EXPECT_EQ(v->value, 10 * k);
              inner.push_back(k);
            },
            inner_spare);
      },
      outer_spare);
  EXPECT_EQ(outer, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(inner, (std::vector<std::size_t>{0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2}));
}

}  // namespace
}  // namespace fb76
