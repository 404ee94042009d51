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
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace fb76 {

// Runs make(i, work) for every i in [0, count) on `threads` threads, the caller's among them,
// and use(i, work) on the calling thread in the order of i, each as soon as its work is made.
// At most 4 x threads works are made ahead of the one in use. The helpers make the works in
// turn; the caller, rather than wait for the work it needs next, makes a later one itself. (Its
// use of the works, the band's stores, which no other thread can do, may then wait for it: the
// works should be short, and the band renderer shares a large patch out in parts for that.)
// `use` gets the work's owner and
// may keep the work (by moving it out) until it hands it back through its third argument,
// recycle(std::move(work)); a work it leaves goes back at once. Works handed back go to `spare`
// (the caller's, kept from call to call) for a later make, which gets them after work.reset():
// the works' buffers keep their room, so the bands and pictures of a run do not grow (and copy,
// and fault in) new ones for every patch.
// What make throws is thrown by the caller when it reaches that work; what use throws stops the
// others after the work they are making.
template <class Work, class Make, class Use>
void make_in_parallel_use_in_order(std::size_t count, unsigned threads, const Make& make, const Use& use,
                                   std::vector<std::unique_ptr<Work>>& spare) {
  struct Slot {
    std::unique_ptr<Work> work;
    std::exception_ptr error;
    bool ready = false;
  };
  std::vector<Slot> slots(count);
  const std::size_t ahead = 4 * static_cast<std::size_t>(threads);
  std::size_t next = 0, used = 0;  // under the mutex: the next work to claim, the works used
  bool stop = false;
  std::mutex mutex;
  std::condition_variable made, room;

  // The next work nobody has claimed, and a work to make it in; none when all are claimed or the
  // caller stopped, or (the caller's, not waiting) when `ahead` works already wait to be used.
  const auto claim = [&](bool wait) -> std::optional<std::pair<std::size_t, std::unique_ptr<Work>>> {
    std::unique_lock lock(mutex);
    while (!stop && next < count && next >= used + ahead) {
      if (!wait) return std::nullopt;
      room.wait(lock);
    }
    if (stop || next >= count) return std::nullopt;
    std::unique_ptr<Work> work;
    if (!spare.empty()) work = std::move(spare.back()), spare.pop_back();
    return std::pair{next++, std::move(work)};
  };

  // Makes the next work if one may be claimed; false when none was.
  const auto make_next = [&](bool wait) -> bool {
    auto claimed = claim(wait);
    if (!claimed) return false;
    auto& [i, work] = *claimed;
    if (work) {
      work->reset();
    } else {
      work = std::make_unique<Work>();
    }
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

  const auto recycle = [&](std::unique_ptr<Work> work) {
    const std::lock_guard lock(mutex);
    spare.push_back(std::move(work));
  };

  // Joined before the slots go, also when `use` throws: the helpers stop at their next claim.
  struct Helpers {
    std::mutex& mutex;
    bool& stop;
    std::condition_variable& room;
    std::vector<std::jthread> threads;
    ~Helpers() {  // the jthreads join after this, as members go
      {
        const std::lock_guard lock(mutex);
        stop = true;
      }
      room.notify_all();
    }
  } helpers{mutex, stop, room, {}};
  for (unsigned t = 1; t < threads && t < count; ++t)
    helpers.threads.emplace_back([&make_next] { while (make_next(true)) {} });

  for (std::size_t i = 0; i < count; ++i) {
    std::unique_lock lock(mutex);
    while (!slots[i].ready) {
      lock.unlock();
      const bool made_one = make_next(false);  // rather than wait, make a later one
      lock.lock();
      if (!made_one) made.wait(lock, [&] { return slots[i].ready; });
    }
    std::unique_ptr<Work> work = std::move(slots[i].work);
    const std::exception_ptr error = slots[i].error;
    lock.unlock();
    if (error) std::rethrow_exception(error);
    use(i, work, recycle);
    if (work) recycle(std::move(work));
    {
      const std::lock_guard keep(mutex);
      ++used;
    }
    room.notify_all();
  }
}

}  // namespace fb76
