// The small object that the render thread and the viewer share besides the memory: pause,
// resume, single steps, watchpoints, a break at an emulated time, pacing and stopping of the
// machine, and where it is.
//
// The render thread meets it at every word write (as the memory's BusMonitor), at the start of
// every band and every patch. The viewer only calls its control functions and reads snapshots.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "framebuffer/bus_monitor.hpp"

namespace fb76 {

// Thrown on the render thread at its next write once the viewer has asked it to stop.
class RenderStopped : public std::runtime_error {
 public:
  RenderStopped() : std::runtime_error("render stopped") {}
};

enum class RunState { running, paused, finished, stopped, failed };

// A watchpoint on words of the memory, by the byte addresses of its first and last word.
struct Watch {
  enum class Kind {
    write,   // pause before any write to the word (first == last)
    change,  // pause before a write that stores a different word than one of the range holds
  };
  int id = 0;
  Kind kind = Kind::write;
  ByteAddress first = 0, last = 0;
};

// Why the machine last came to a halt, and where it stood.
struct Stop {
  enum class Kind { none, viewer, writes, patch, watch, time };
  Kind kind = Kind::none;
  std::uint64_t sequence = 0;  // 1 for the first halt, 2 for the next...
  std::uint64_t writes = 0;    // word writes done: the machine stands before write writes + 1
  std::optional<double> emulated_seconds;
  bool at_write = false;       // held at a word write (else at the start of a patch)
  ByteAddress address = 0;     // the write held back: where, and the word it holds and would store
  std::uint16_t old_word = 0, new_word = 0;
  int band = -1;
  std::int64_t patch = -1;
  Watch watch;                 // kind watch: which one
  double break_seconds = 0;    // kind time: the break's time
};

class RunControl : public BusMonitor {
 public:
  static constexpr std::size_t kRecentWrites = 64;
  static constexpr int kPaces1976[] = {1, 10, 100, 1000};  // times faster than the 1976 machine

  struct Snapshot {
    RunState state = RunState::running;
    bool halted = false;            // the render thread waits for a resume: the memory holds still
    bool held_by_pace = false;      // the render thread waits for real time to catch up
    int band = -1;                  // -1 before the first band
    std::int64_t patch = -1;        // index of the patch being subdivided in the band
    std::uint64_t writes = 0;       // word writes so far
    std::optional<double> emulated_seconds;  // the 1976 time of the job so far, when a clock is set
    double writes_per_second = 0;   // the pace in writes; 0 is as fast as the host can
    int pace_1976 = 0;              // the pace in emulated time: real = emulated / this; 0 off
    std::vector<Watch> watches;
    std::optional<double> break_seconds;  // the break at an emulated time
    Stop stop;                      // the last halt
    std::string error;              // when failed
    std::array<ByteAddress, kRecentWrites> recent{};  // the last writes' addresses, newest first
    std::size_t recent_count = 0;
  };

  // Set up, before the render thread starts. The clock gives the emulated seconds of the job
  // so far; it is called on the render thread only, at every write, band and patch while the
  // job runs, at times with this object's lock held (so it must be cheap, a running total, and
  // must not call back into it). The time source gives real seconds: a steady clock unless a test
  // injects a fake one.
  void set_clock(std::function<double()> emulated_seconds);
  void set_time_source(std::function<double()> real_seconds);
  // Called (on the render thread, without this object's lock) whenever the machine comes to a
  // halt or its render ends, so that a viewer blocked waiting for events can wake and redraw.
  // Clear it (nullptr) before whatever it calls goes away.
  void set_on_halt(std::function<void()> wake);

  // The viewer's side.
  // Pauses the machine and returns once no further bus cycle can happen: the render thread is
  // held at a halt (at its next word write or patch start), or the render is over, or it has
  // not met the run control yet (its first write will halt).
  void pause();
  void resume();
  void toggle_pause();
  void step_writes(std::uint64_t n);  // let n more writes through, then pause
  void step_patch();                  // run to the start of the next patch, then pause
  void pause_at_write(std::uint64_t n);  // pause before write number n + 1 (for scripts)
  void set_writes_per_second(double rate);  // 0: as fast as the host can; ends a 1976 pace
  void set_pace_1976(int times_faster);  // one of kPaces1976, 0 off; needs a clock
  int watch_writes(ByteAddress address);  // returns the watch's id
  int watch_changes(ByteAddress first, ByteAddress last);
  void clear_watch(int id);
  void break_at_time(double emulated_seconds);  // pause once emulated time >= it; needs a clock
  void clear_time_break();
  void stop();  // the render thread throws RenderStopped at its next write
  // For a new render of the same machine (a reload), once the last render thread has ended:
  // running, no writes, no halt; the watches, the pace and a time break stay.
  void restart();
  Snapshot snapshot() const;

  // The render thread's side.
  void before_write(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word) override;
  // The band program's runs (the clears, the spooling, the display load) go whole while nothing
  // needs their words one by one: no pause, step, pace, watch or break is set. A pause asked
  // for during such a run halts at the first write after it (a run of the clear is 1,024 words).
  bool takes_runs() const override { return !attention_.load(std::memory_order_acquire); }
  void before_write_run(ByteAddress first, std::size_t words) override;
  void before_band(int band);
  void before_patch(std::size_t patch);
  void finish(RunState how, const std::string& error = "");

 private:
  void pause_with(Stop::Kind why);
  void wait_while_paused(std::unique_lock<std::mutex>& lock, const Stop& where);
  bool watch_hit(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word, Stop& where) const;
  bool time_reached(double now) const;
  void pace(std::unique_lock<std::mutex>& lock, const Stop& where);
  double pace_wait();
  double real_now() const;
  double publish_time();
  Stop here() const;
  void update_attention();
  void met_render_thread();
  void notify_halt();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Read without the lock on every write: true when the slow path must be taken.
  std::atomic<bool> attention_{true};
  std::function<double()> clock_;  // called on the render thread only
  std::function<double()> real_seconds_;
  std::mutex on_halt_mutex_;
  std::function<void()> on_halt_;
  // Set (under the lock) once the render thread has taken the slow path of a hook: until then
  // no write has happened, and the fast path is closed to it (attention_ starts true).
  bool met_render_thread_ = false;

  RunState state_ = RunState::running;
  Stop::Kind pause_kind_ = Stop::Kind::viewer;  // why the state became paused
  bool halted_ = false;
  bool held_by_pace_ = false;
  bool stop_requested_ = false;
  std::uint64_t pause_after_writes_ = UINT64_MAX;  // pause once this many writes are done
  bool pause_at_next_patch_ = false;
  std::vector<Watch> watches_;
  int next_watch_id_ = 1;
  std::optional<double> break_seconds_;
  Stop stop_;

  // Pacing: the work done since the pace's origin may not run ahead of the real time since it.
  double rate_ = 0;
  int pace_1976_ = 0;
  bool pace_restart_ = true;  // take a new origin at the next write
  double pace_start_real_ = 0;
  std::uint64_t pace_start_writes_ = 0;
  double pace_start_emulated_ = 0;

  std::atomic<int> band_{-1};
  std::atomic<std::int64_t> patch_{-1};
  std::atomic<std::uint64_t> writes_{0};
  std::atomic<double> emulated_{0};
  std::array<std::atomic<ByteAddress>, kRecentWrites> recent_{};
  std::string error_;
};

}  // namespace fb76
