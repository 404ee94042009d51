// Work made on several host threads and used in order on one: the band renderer subdivides
// patches in parallel and stores their fragments into the one memory in patch order, so the
// machine sees the same bus cycles whatever the number of threads (docs/benchmarks.md).
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "renderer/helper_threads.hpp"

namespace fb76 {

// Works made ahead of the one in use, at most, per thread: room for the helpers to go on while
// the caller stores a band's large patch, made in parts (4 until 2026-12-23: the close-up on two
// threads took 1.1 times as long).
inline constexpr std::size_t kWorksAheadPerThread = 16;

namespace ordered_work_detail {

// What the caller and the helpers share, under `mutex`.
struct Shared {
  std::mutex mutex;
  std::condition_variable made, room, job_done;
  std::size_t next = 0, used = 0;  // the next work to claim, the works used
  bool stop = false;
  // A job shared out (OrderedCrew::for_each): its items job_next .. job_count - 1 not taken yet,
  // job_left not done yet, and the first exception one threw.
  const std::function<void(std::size_t)>* job = nullptr;
  std::size_t job_next = 0, job_count = 0, job_left = 0;
  std::exception_ptr job_error;

  bool job_waiting() const { return job_next < job_count; }
  // Runs the job's next item, if one is left; the lock is held on entry and on return.
  bool run_job_item(std::unique_lock<std::mutex>& lock) {
    if (!job_waiting()) return false;
    const std::size_t k = job_next++;
    const std::function<void(std::size_t)>& f = *job;
    lock.unlock();
    std::exception_ptr error;
    try {
      f(k);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !job_error) job_error = error;
    if (--job_left == 0) job_done.notify_all();
    return true;
  }
};

}  // namespace ordered_work_detail

// What `use` gets besides its work. crew(std::move(work)) hands a work back, reset, for a later
// make.
// crew.for_each(n, job) runs job(k) for every k in [0, n) on all the threads: on the caller, and
// on each helper before the next work it makes; it returns when all are done, and then throws
// the first exception a job threw.
template <class Work>
class OrderedCrew {
 public:
  OrderedCrew(ordered_work_detail::Shared& shared, std::vector<std::unique_ptr<Work>>& spare)
      : shared_(shared), spare_(spare) {}

  void operator()(std::unique_ptr<Work> work) const {
    work->reset();  // what it holds for others (the fragments' blocks) goes back now
    const std::lock_guard lock(shared_.mutex);
    spare_.push_back(std::move(work));
  }

  template <class Job>
  void for_each(std::size_t n, const Job& job) const {
    if (n == 0) return;
    const std::function<void(std::size_t)> f = [&job](std::size_t k) { job(k); };
    std::unique_lock lock(shared_.mutex);
    shared_.job = &f;
    shared_.job_next = 0, shared_.job_count = n, shared_.job_left = n;
    shared_.room.notify_all();
    while (shared_.run_job_item(lock)) {
    }
    shared_.job_done.wait(lock, [this] { return shared_.job_left == 0; });
    shared_.job = nullptr, shared_.job_next = shared_.job_count = 0;
    if (const std::exception_ptr error = std::exchange(shared_.job_error, nullptr)) {
      lock.unlock();
      std::rethrow_exception(error);
    }
  }

 private:
  ordered_work_detail::Shared& shared_;
  std::vector<std::unique_ptr<Work>>& spare_;
};

// Runs make(i, work) for every i in [0, count) on `threads` threads, the caller's among them, and
// use(i, work, crew) on the calling thread in the order of i, each as soon as its work is made. At
// most kWorksAheadPerThread x threads works are made ahead of the one in use. The helpers make the
// works in turn, and take the items of a job the caller shares out (crew.for_each) before any
// further work; they help until the last work is used, so a job may come with it. The caller,
// rather than wait for the work it needs next, makes a later one itself. (Its use of the works, the
// band's stores, which no other thread can do, may then wait for it: the works should be short, and
// the band renderer shares a large patch out in parts for that.) `use` may keep the work (by moving
// it out) until it hands it back through the crew; a work it leaves goes back at once. Works handed
// back are reset, and go to `spare` (the caller's, kept from call to call) for a later make, which
// resets them again: what a work keeps through its reset (the room of a buffer of its own) then
// serves the bands and pictures of a run, which do not grow (and fault in) new ones for every
// patch. What make throws is thrown by the caller when it reaches that work; what use throws stops
// the others after the work they are making.
template <class Work, class Make, class Use>
void make_in_parallel_use_in_order(std::size_t count, unsigned threads, const Make& make, const Use& use,
                                   std::vector<std::unique_ptr<Work>>& spare) {
  struct Slot {
    std::unique_ptr<Work> work;
    std::exception_ptr error;
    bool ready = false;
  };
  std::vector<Slot> slots(count);
  const std::size_t ahead = kWorksAheadPerThread * threads;
  ordered_work_detail::Shared s;
  const OrderedCrew<Work> crew(s, spare);

  const auto claimable = [&] { return s.next < count && s.next < s.used + ahead; };
  // Makes work i in a spare work (or a new one); the lock is held on entry and on return.
  const auto make_claimed = [&](std::unique_lock<std::mutex>& lock) {
    const std::size_t i = s.next++;
    std::unique_ptr<Work> work;
    if (!spare.empty()) work = std::move(spare.back()), spare.pop_back();
    lock.unlock();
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
    lock.lock();
    slots[i].work = std::move(work);
    slots[i].error = error;
    slots[i].ready = true;
    s.made.notify_all();
  };

  // A helper: the job's items first, then the next work, until the caller is done.
  const auto help = [&] {
    std::unique_lock lock(s.mutex);
    for (;;) {
      s.room.wait(lock, [&] { return s.stop || s.job_waiting() || claimable(); });
      if (s.run_job_item(lock)) continue;
      if (s.stop) return;
      make_claimed(lock);
    }
  };

  // The calling thread's helpers (kept from call to call, renderer/helper_threads.hpp), or, in a
  // call made from a work of another, helpers of its own; done before the slots go, also when
  // `use` throws: they stop at their next claim.
  std::optional<HelperThreads> own;
  HelperThreads& kept = HelperThreads::of_this_thread();
  struct Helpers {
    ordered_work_detail::Shared& s;
    HelperThreads& threads;
    bool started = false;
    ~Helpers() {
      {
        const std::lock_guard lock(s.mutex);
        s.stop = true;
      }
      s.room.notify_all();
      if (started) threads.wait();
    }
  } helpers{s, kept.busy() ? own.emplace() : kept};
  if (const std::size_t n = std::min<std::size_t>(threads, count); n > 1) {
    helpers.threads.start(static_cast<unsigned>(n - 1), help);
    helpers.started = true;
  }

  for (std::size_t i = 0; i < count; ++i) {
    std::unique_lock lock(s.mutex);
    while (!slots[i].ready) {
      if (claimable()) {
        make_claimed(lock);  // rather than wait, make a later one
      } else {
        s.made.wait(lock);
      }
    }
    std::unique_ptr<Work> work = std::move(slots[i].work);
    const std::exception_ptr error = slots[i].error;
    lock.unlock();
    if (error) std::rethrow_exception(error);
    use(i, work, crew);
    if (work) crew(std::move(work));
    {
      const std::lock_guard keep(s.mutex);
      ++s.used;
    }
    s.room.notify_all();
  }
}

}  // namespace fb76
