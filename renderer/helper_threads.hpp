// Host threads kept from one parallel call to the next (renderer/ordered_work.hpp). A thread
// started and joined for each picture cost some 44 µs on this machine, and its stack and
// thread-local buffers were faulted in again every time (docs/benchmarks-log.md, "Smaller
// fragments, helper threads kept, the bus's cycles inline"); kept, a thread
// waits between calls, and ends with the thread that owns it. The threads block every signal: a
// signal sent to the process reaches a thread of the program's own, where the commit of the
// outputs looks for it (framebuffer/interruption.hpp), not a helper waiting for work.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fb76 {

class HelperThreads {
 public:
  HelperThreads() = default;
  HelperThreads(const HelperThreads&) = delete;
  HelperThreads& operator=(const HelperThreads&) = delete;
  ~HelperThreads();  // each thread ends once it is between tasks, and is joined

  // Runs task() once on each of n threads (started where fewer are kept), and returns at once.
  // Throws std::logic_error while an earlier task has not been waited for, and what starting a
  // thread throws (then no thread runs the task). The task must not throw: as on a thread of its
  // own, that would end the program.
  void start(unsigned n, std::function<void()> task);
  // Returns once every thread has returned from the task start() gave.
  void wait();

  unsigned kept() const;
  bool busy() const;  // a task started and not yet waited for

  // The calling thread's own, kept until that thread ends.
  static HelperThreads& of_this_thread();

 private:
  void serve();
  void keep(unsigned n);  // at least n threads, each waiting for a round

  mutable std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::function<void()> task_;
  std::uint64_t round_ = 0;  // of start(): each thread runs each round's task once
  unsigned to_start_ = 0, running_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace fb76
