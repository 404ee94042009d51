// Work made on several host threads and used in order on one: the band renderer subdivides
// patches in parallel and stores their fragments into the one memory in patch order, so the
// machine sees the same bus cycles whatever the number of threads (docs/benchmarks.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace fb76 {

// Runs make(i, work) for every i in [0, count) on `threads` threads, the caller's among them,
// and use(i, work) on the calling thread in the order of i, each as soon as its work is made;
// a work is freed once used. What make throws is thrown by the caller when it reaches that
// work; what use throws stops the others after the work they are making.
template <class Work, class Make, class Use>
void make_in_parallel_use_in_order(std::size_t count, unsigned threads, const Make& make, const Use& use) {
  struct Slot {
    std::unique_ptr<Work> work;
    std::exception_ptr error;
    bool ready = false;
  };
  std::vector<Slot> slots(count);
  std::mutex mutex;
  std::condition_variable made;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};

  // Makes the next work nobody has claimed; false when none is left.
  const auto make_next = [&]() -> bool {
    const std::size_t i = next.fetch_add(1);
    if (i >= count || stop.load()) return false;
    auto work = std::make_unique<Work>();
    std::exception_ptr error;
    try {
      make(i, *work);
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard lock(mutex);
      slots[i].work = std::move(work);
      slots[i].error = error;
      slots[i].ready = true;
    }
    made.notify_all();
    return true;
  };

  // Joined before the slots go, also when `use` throws: the helpers stop at their next claim.
  struct Helpers {
    std::atomic<bool>& stop;
    std::vector<std::jthread> threads;
    ~Helpers() { stop.store(true); }  // the jthreads join after this, as members go
  } helpers{stop, {}};
  for (unsigned t = 1; t < threads && t < count; ++t)
    helpers.threads.emplace_back([&make_next] { while (make_next()) {} });

  for (std::size_t i = 0; i < count; ++i) {
    std::unique_lock lock(mutex);
    while (!slots[i].ready) {
      lock.unlock();
      const bool made_one = make_next();  // rather than wait, make a later one
      lock.lock();
      if (!made_one) made.wait(lock, [&] { return slots[i].ready; });
    }
    std::unique_ptr<Work> work = std::move(slots[i].work);
    const std::exception_ptr error = slots[i].error;
    lock.unlock();
    if (error) std::rethrow_exception(error);
    use(i, *work);
  }
}

}  // namespace fb76
