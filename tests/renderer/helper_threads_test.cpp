// Helper threads kept from call to call (renderer/helper_threads.hpp): a task runs once on each
// of the threads asked for, none of them the caller's, at the same time; wait() returns when
// all have finished; the next call runs on the same threads, starting only those missing; and
// the helpers block every signal, which then reaches the program's own threads.
#include "renderer/helper_threads.hpp"

#include <gtest/gtest.h>

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <csignal>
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
  // Each waits until all three have arrived (for a few seconds at most): they all see the three
  // only if they run at once.
  std::atomic<unsigned> saw_all{0};
  helpers.start(3, [&] {
    seen.add();
    ++arrived;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (arrived.load() < 3 && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
    if (arrived.load() == 3) ++saw_all;
  });
  helpers.wait();
  EXPECT_EQ(saw_all.load(), 3u) << "not at the same time";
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

TEST(HelperThreads, ManyRoundsWithMoreThreadsKeptThanAskedForRunEachTaskOnceAThread) {
  HelperThreads helpers;
  helpers.start(4, [] {});
  helpers.wait();
  for (unsigned round = 0; round < 500; ++round) {
    const unsigned n = round % 5;  // 0 to 4 of the 4 kept
    Seen seen;
    helpers.start(n, [&] { seen.add(); });
    helpers.wait();
    ASSERT_EQ(seen.ids.size(), n) << "round " << round;
    ASSERT_EQ(seen.distinct().size(), n) << "round " << round;
  }
  EXPECT_EQ(helpers.kept(), 4u);
  EXPECT_FALSE(helpers.busy());
}

TEST(HelperThreads, TheHelpersBlockEverySignal) {
  HelperThreads helpers;
  std::atomic<int> unblocked{-1};
  helpers.start(1, [&] {
    sigset_t mask;
    pthread_sigmask(SIG_BLOCK, nullptr, &mask);
    int open = 0;
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGUSR1}) open += sigismember(&mask, s) ? 0 : 1;
    unblocked = open;
  });
  helpers.wait();
  EXPECT_EQ(unblocked.load(), 0);
  sigset_t mine;
  pthread_sigmask(SIG_BLOCK, nullptr, &mine);
  EXPECT_FALSE(sigismember(&mine, SIGINT)) << "the caller's own mask is as it was";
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
  EXPECT_TRUE(helpers.busy());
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
