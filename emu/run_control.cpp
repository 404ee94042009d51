#include "emu/run_control.hpp"

#include <algorithm>
#include <thread>

namespace fb76 {

namespace {
constexpr auto relaxed = std::memory_order_relaxed;
}

void RunControl::update_attention() {
  attention_.store(stop_requested_ || state_ == RunState::paused || rate_ > 0 ||
                       pause_after_writes_ != UINT64_MAX,
                   std::memory_order_release);
}

void RunControl::pause() {
  std::lock_guard lock(mutex_);
  if (state_ == RunState::running) state_ = RunState::paused;
  update_attention();
}

void RunControl::resume() {
  {
    std::lock_guard lock(mutex_);
    if (state_ == RunState::paused) state_ = RunState::running;
    pause_after_writes_ = UINT64_MAX;
    pause_at_next_patch_ = false;
    pace_start_ = std::chrono::steady_clock::now();
    pace_start_writes_ = writes_.load(relaxed);
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::toggle_pause() {
  bool paused;
  {
    std::lock_guard lock(mutex_);
    paused = state_ == RunState::paused;
  }
  paused ? resume() : pause();
}

void RunControl::step_writes(std::uint64_t n) {
  {
    std::lock_guard lock(mutex_);
    pause_after_writes_ = writes_.load(relaxed) + n;
    if (state_ == RunState::paused) state_ = RunState::running;
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::step_patch() {
  {
    std::lock_guard lock(mutex_);
    pause_at_next_patch_ = true;
    if (state_ == RunState::paused) state_ = RunState::running;
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::pause_at_write(std::uint64_t n) {
  std::lock_guard lock(mutex_);
  pause_after_writes_ = n;
  update_attention();
}

void RunControl::set_writes_per_second(double rate) {
  {
    std::lock_guard lock(mutex_);
    rate_ = std::max(0.0, rate);
    pace_start_ = std::chrono::steady_clock::now();
    pace_start_writes_ = writes_.load(relaxed);
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
    update_attention();
  }
  wake_.notify_all();
}

RunControl::Snapshot RunControl::snapshot() const {
  Snapshot s;
  {
    std::lock_guard lock(mutex_);
    s.state = state_;
    s.writes_per_second = rate_;
    s.error = error_;
  }
  s.band = band_.load(relaxed);
  s.patch = patch_.load(relaxed);
  s.writes = writes_.load(relaxed);
  s.recent_count = static_cast<std::size_t>(std::min<std::uint64_t>(s.writes, kRecentWrites));
  for (std::size_t k = 0; k < s.recent_count; ++k)
    s.recent[k] = recent_[(s.writes - 1 - k) % kRecentWrites].load(relaxed);
  return s;
}

void RunControl::before_write(ByteAddress address, std::uint16_t) {
  if (attention_.load(std::memory_order_acquire)) {
    std::unique_lock lock(mutex_);
    if (writes_.load(relaxed) >= pause_after_writes_ && state_ == RunState::running) {
      state_ = RunState::paused;
      pause_after_writes_ = UINT64_MAX;
      update_attention();
    }
    wait_while_paused(lock);
    pace(lock);
  }
  // Only this thread writes these; the viewer reads them (possibly a little stale).
  const std::uint64_t n = writes_.load(relaxed);
  recent_[n % kRecentWrites].store(address, relaxed);
  writes_.store(n + 1, std::memory_order_release);
}

void RunControl::wait_while_paused(std::unique_lock<std::mutex>& lock) {
  wake_.wait(lock, [this] { return state_ != RunState::paused || stop_requested_; });
  if (stop_requested_) throw RenderStopped();
}

// Holds the writes back to the chosen rate, in sleeps of at least a millisecond.
void RunControl::pace(std::unique_lock<std::mutex>& lock) {
  while (rate_ > 0) {
    const double allowed =
        rate_ * std::chrono::duration<double>(std::chrono::steady_clock::now() - pace_start_).count();
    const double ahead = static_cast<double>(writes_.load(relaxed) - pace_start_writes_) - allowed;
    if (ahead < 1) return;
    const auto wait = std::chrono::duration<double>(std::max(ahead / rate_, 0.001));
    wake_.wait_for(lock, wait);
    if (stop_requested_) throw RenderStopped();
    wait_while_paused(lock);
  }
}

void RunControl::before_band(int band) {
  band_.store(band, relaxed);
  patch_.store(-1, relaxed);
}

void RunControl::before_patch(std::size_t patch) {
  patch_.store(static_cast<std::int64_t>(patch), relaxed);
  std::unique_lock lock(mutex_);
  if (pause_at_next_patch_) {
    pause_at_next_patch_ = false;
    state_ = RunState::paused;
    update_attention();
  }
  wait_while_paused(lock);
}

void RunControl::finish(RunState how, const std::string& error) {
  std::lock_guard lock(mutex_);
  state_ = how;
  error_ = error;
  update_attention();
}

}  // namespace fb76
