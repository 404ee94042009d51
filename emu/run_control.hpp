// The small object that the render thread and the viewer share besides the memory: pause,
// resume, single steps, pacing and stopping of the machine, and where it is.
//
// The render thread meets it at every word write (as the memory's BusMonitor), at the start of
// every band and every patch. The viewer only calls its control functions and reads snapshots.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include "framebuffer/bus_monitor.hpp"

namespace fb76 {

// Thrown on the render thread at its next write once the viewer has asked it to stop.
class RenderStopped : public std::runtime_error {
 public:
  RenderStopped() : std::runtime_error("render stopped") {}
};

enum class RunState { running, paused, finished, stopped, failed };

class RunControl : public BusMonitor {
 public:
  static constexpr std::size_t kRecentWrites = 64;

  struct Snapshot {
    RunState state = RunState::running;
    int band = -1;                  // -1 before the first band
    std::int64_t patch = -1;        // index of the patch being subdivided in the band
    std::uint64_t writes = 0;       // word writes so far
    double writes_per_second = 0;   // the pace; 0 is as fast as the host can
    std::string error;              // when failed
    std::array<ByteAddress, kRecentWrites> recent{};  // the last writes' addresses, newest first
    std::size_t recent_count = 0;
  };

  // The viewer's side.
  void pause();
  void resume();
  void toggle_pause();
  void step_writes(std::uint64_t n);  // let n more writes through, then pause
  void step_patch();                  // run to the start of the next patch, then pause
  void pause_at_write(std::uint64_t n);  // pause before write number n + 1 (for scripts)
  void set_writes_per_second(double rate);
  void stop();  // the render thread throws RenderStopped at its next write
  Snapshot snapshot() const;

  // The render thread's side.
  void before_write(ByteAddress address, std::uint16_t value) override;
  void before_band(int band);
  void before_patch(std::size_t patch);
  void finish(RunState how, const std::string& error = "");

 private:
  void wait_while_paused(std::unique_lock<std::mutex>& lock);
  void pace(std::unique_lock<std::mutex>& lock);
  void update_attention();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Read without the lock on every write: true when the slow path must be taken.
  std::atomic<bool> attention_{false};

  RunState state_ = RunState::running;
  bool stop_requested_ = false;
  std::uint64_t pause_after_writes_ = UINT64_MAX;  // pause once this many writes are done
  bool pause_at_next_patch_ = false;
  double rate_ = 0;
  std::chrono::steady_clock::time_point pace_start_;
  std::uint64_t pace_start_writes_ = 0;

  std::atomic<int> band_{-1};
  std::atomic<std::int64_t> patch_{-1};
  std::atomic<std::uint64_t> writes_{0};
  std::array<std::atomic<ByteAddress>, kRecentWrites> recent_{};
  std::string error_;
};

}  // namespace fb76
