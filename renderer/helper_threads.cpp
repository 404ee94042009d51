#include "renderer/helper_threads.hpp"

#include <pthread.h>

#include <csignal>
#include <stdexcept>
#include <utility>

namespace fb76 {

HelperThreads::~HelperThreads() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void HelperThreads::start(unsigned n, std::function<void()> task) {
  {
    const std::lock_guard lock(mutex_);
    if (to_start_ > 0 || running_ > 0) throw std::logic_error("HelperThreads::start: the last task was not waited for");
    // The threads first, the task after them: if one cannot be started, none has taken it.
    keep(n);
    task_ = std::move(task);
    ++round_;
    to_start_ = n;
  }
  wake_.notify_all();
}

void HelperThreads::keep(unsigned n) {
  // A thread starts with its creator's signal mask: every signal blocked while they are made.
  struct AllBlocked {
    sigset_t before;
    AllBlocked() {
      sigset_t all;
      sigfillset(&all);
      pthread_sigmask(SIG_BLOCK, &all, &before);
    }
    ~AllBlocked() { pthread_sigmask(SIG_SETMASK, &before, nullptr); }
  } blocked;
  while (threads_.size() < n) threads_.emplace_back([this] { serve(); });
}

void HelperThreads::wait() {
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [this] { return to_start_ == 0 && running_ == 0; });
  task_ = nullptr;
}

unsigned HelperThreads::kept() const {
  const std::lock_guard lock(mutex_);
  return static_cast<unsigned>(threads_.size());
}

bool HelperThreads::busy() const {
  const std::lock_guard lock(mutex_);
  return to_start_ > 0 || running_ > 0;
}

HelperThreads& HelperThreads::of_this_thread() {
  thread_local HelperThreads threads;
  return threads;
}

void HelperThreads::serve() {
  std::uint64_t served = 0;  // the last round this thread ran
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (to_start_ > 0 && round_ != served); });
    if (stop_) return;
    served = round_, --to_start_, ++running_;
    lock.unlock();
    task_();
    lock.lock();
    if (--running_ == 0 && to_start_ == 0) finished_.notify_all();
  }
}

}  // namespace fb76
