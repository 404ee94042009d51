// Independent pieces of work shared out to host threads: the band renderer shades the fragments
// that will be stored on several threads at once (renderer/band_renderer.cpp), each piece into
// its own results and counts, so what is computed does not depend on which thread took it.
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace fb76 {

// Runs work(i) once for every i in [0, count) on `threads` threads, the caller's among them,
// each thread taking the next i nobody has taken. Returns when all are done; then rethrows the
// first exception a work threw (the others stop at their next claim).
template <class Work>
void for_each_in_parallel(std::size_t count, unsigned threads, const Work& work) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  const auto run = [&] {
    for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < count;) {
      try {
        work(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    for (unsigned t = 1; t < threads && t < count; ++t) helpers.emplace_back(run);
    run();
  }  // the helpers join here
  if (error) std::rethrow_exception(error);
}

}  // namespace fb76
