// Helper threads kept from call to call (renderer/helper_threads.hpp): a task runs once on each
// of the threads asked for, none of them the caller's, at the same time; wait() returns when
// all have finished; the next call runs on the same threads, starting only those missing.
#include "renderer/helper_threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace fb76 {
namespace {

struct Seen {
  std::mutex mutex;
  std::multiset<std::thread::id> ids;
  void add() {
    const std::lock_guard lock(mutex);
    ids.insert(std::this_thread::get_id());
  }
  std::set<std::thread::id> distinct() {
    const std::lock_guard lock(mutex);
    return {ids.begin(), ids.end()};
  }
};

TEST(HelperThreads, ATaskRunsOnceOnEachThreadAskedForAtTheSameTime) {
  HelperThreads helpers;
  Seen seen;
  std::atomic<unsigned> arrived{0};
  // Each waits until all three have arrived: they can only finish if they run at once.
  helpers.start(3, [&] {
    seen.add();
    ++arrived;
    while (arrived.load() < 3) std::this_thread::yield();
  });
  helpers.wait();
  EXPECT_EQ(seen.ids.size(), 3u) << "once on each";
  EXPECT_EQ(seen.distinct().size(), 3u);
  EXPECT_EQ(seen.ids.count(std::this_thread::get_id()), 0u) << "not on the caller";
}

TEST(HelperThreads, TheNextTaskRunsOnTheThreadsKept) {
  HelperThreads helpers;
  Seen first, second, third;
  helpers.start(2, [&] { first.add(); });
  helpers.wait();
  helpers.start(2, [&] { second.add(); });
  helpers.wait();
  EXPECT_EQ(helpers.kept(), 2u);
  EXPECT_EQ(second.distinct(), first.distinct()) << "no thread started anew";
  // Fewer than are kept: each of them once; more: the missing ones started.
  helpers.start(1, [&] { third.add(); });
  helpers.wait();
  EXPECT_EQ(third.ids.size(), 1u);
  EXPECT_EQ(first.distinct().count(*third.ids.begin()), 1u);
  helpers.start(4, [] {});
  helpers.wait();
  EXPECT_EQ(helpers.kept(), 4u);
}

TEST(HelperThreads, WaitReturnsOnlyOnceEveryTaskHasReturned) {
  HelperThreads helpers;
  std::atomic<unsigned> done{0};
  helpers.start(2, [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++done;
  });
  helpers.wait();
  EXPECT_EQ(done.load(), 2u);
}

TEST(HelperThreads, AStartBeforeTheLastTaskWasWaitedForIsRefused) {
  HelperThreads helpers;
  std::atomic<bool> go{false};
  helpers.start(1, [&] {
    while (!go.load()) std::this_thread::yield();
  });
  EXPECT_THROW(helpers.start(1, [] {}), std::logic_error);
  go = true;
  helpers.wait();
  helpers.start(1, [] {});  // waited for: accepted
  helpers.wait();
}

TEST(HelperThreads, EachThreadHasItsOwn) {
  HelperThreads* mine = &HelperThreads::of_this_thread();
  HelperThreads* other = nullptr;
  std::thread([&] { other = &HelperThreads::of_this_thread(); }).join();
  EXPECT_EQ(&HelperThreads::of_this_thread(), mine);
  EXPECT_NE(other, mine);
}

}  // namespace
}  // namespace fb76
