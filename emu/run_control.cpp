#include "emu/run_control.hpp"

#include <algorithm>
#include <chrono>

namespace fb76 {

namespace {
constexpr auto relaxed = std::memory_order_relaxed;

// The render thread re-checks the pace at least this often while it waits, so that a fake
// time source that a test moves on is noticed, and a real one is followed closely.
constexpr double kLongestPaceWait = 0.05;
constexpr double kShortestPaceWait = 0.001;
}  // namespace

void RunControl::set_clock(std::function<double()> emulated_seconds) {
  std::lock_guard lock(mutex_);
  clock_ = std::move(emulated_seconds);
}

void RunControl::set_time_source(std::function<double()> real_seconds) {
  std::lock_guard lock(mutex_);
  real_seconds_ = std::move(real_seconds);
  pace_restart_ = true;
}

void RunControl::set_on_halt(std::function<void()> wake) {
  std::lock_guard lock(on_halt_mutex_);
  on_halt_ = std::move(wake);
}

void RunControl::notify_halt() {
  std::lock_guard lock(on_halt_mutex_);
  if (on_halt_) on_halt_();
}

void RunControl::update_attention() {
  attention_.store(!met_render_thread_ || stop_requested_ || state_ == RunState::paused || rate_ > 0 || pace_1976_ > 0 ||
                       pause_after_writes_ != UINT64_MAX || !watches_.empty() || break_seconds_,
                   std::memory_order_release);
}

// A write the render thread has already let through (past its check, not yet landed) must land
// before pause() returns, so it waits for the halt; a paced render thread is woken to take it.
void RunControl::pause() {
  std::unique_lock lock(mutex_);
  if (state_ == RunState::running) pause_with(Stop::Kind::viewer);
  wake_.notify_all();
  wake_.wait(lock, [this] {
    return !met_render_thread_ || halted_ || state_ != RunState::paused || stop_requested_;
  });
}

// The render thread's first slow path: from here on a write may be in flight.
void RunControl::met_render_thread() {
  if (met_render_thread_) return;
  met_render_thread_ = true;
  update_attention();
}

void RunControl::pause_with(Stop::Kind why) {
  state_ = RunState::paused;
  pause_kind_ = why;
  update_attention();
}

void RunControl::resume() {
  {
    std::lock_guard lock(mutex_);
    if (state_ == RunState::paused) state_ = RunState::running;
    pause_after_writes_ = UINT64_MAX;
    pause_at_next_patch_ = false;
    pace_restart_ = true;  // the pace does not catch up on the time spent paused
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
    pace_restart_ = true;
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::step_patch() {
  {
    std::lock_guard lock(mutex_);
    pause_at_next_patch_ = true;
    if (state_ == RunState::paused) state_ = RunState::running;
    pace_restart_ = true;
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
    pace_1976_ = 0;
    pace_restart_ = true;
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::set_pace_1976(int times_faster) {
  {
    std::lock_guard lock(mutex_);
    if (times_faster != 0 && std::ranges::find(kPaces1976, times_faster) == std::end(kPaces1976))
      throw std::invalid_argument("the 1976 pace is 1, 10, 100 or 1000 times faster, not " +
                                  std::to_string(times_faster));
    if (times_faster != 0 && !clock_) throw std::logic_error("a 1976 pace needs the emulated clock");
    pace_1976_ = times_faster;
    rate_ = 0;
    pace_restart_ = true;
    update_attention();
  }
  wake_.notify_all();
}

int RunControl::watch_writes(ByteAddress address) {
  std::lock_guard lock(mutex_);
  const ByteAddress word = address & ~ByteAddress{1};
  watches_.push_back({next_watch_id_, Watch::Kind::write, word, word});
  update_attention();
  return next_watch_id_++;
}

int RunControl::watch_changes(ByteAddress first, ByteAddress last) {
  std::lock_guard lock(mutex_);
  watches_.push_back({next_watch_id_, Watch::Kind::change, first & ~ByteAddress{1}, last & ~ByteAddress{1}});
  update_attention();
  return next_watch_id_++;
}

void RunControl::clear_watch(int id) {
  std::lock_guard lock(mutex_);
  std::erase_if(watches_, [id](const Watch& w) { return w.id == id; });
  update_attention();
}

void RunControl::break_at_time(double emulated_seconds) {
  std::lock_guard lock(mutex_);
  if (!clock_) throw std::logic_error("a break at an emulated time needs the emulated clock");
  break_seconds_ = emulated_seconds;
  update_attention();
}

void RunControl::clear_time_break() {
  std::lock_guard lock(mutex_);
  break_seconds_.reset();
  update_attention();
}

void RunControl::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
    update_attention();
  }
  wake_.notify_all();
}

void RunControl::restart() {
  {
    std::lock_guard lock(mutex_);
    state_ = RunState::running;
    pause_kind_ = Stop::Kind::viewer;
    halted_ = held_by_pace_ = stop_requested_ = false;
    pause_after_writes_ = UINT64_MAX;
    pause_at_next_patch_ = false;
    pace_restart_ = true;
    met_render_thread_ = false;
    error_.clear();
    band_.store(-1, relaxed);
    patch_.store(-1, relaxed);
    writes_.store(0, relaxed);
    emulated_.store(0, relaxed);
    update_attention();
  }
}

RunControl::Snapshot RunControl::snapshot() const {
  Snapshot s;
  {
    std::lock_guard lock(mutex_);
    s.state = state_;
    s.halted = halted_;
    s.held_by_pace = held_by_pace_;
    s.writes_per_second = rate_;
    s.pace_1976 = pace_1976_;
    s.watches = watches_;
    s.break_seconds = break_seconds_;
    s.stop = stop_;
    s.error = error_;
    if (clock_) s.emulated_seconds = emulated_.load(relaxed);
  }
  s.band = band_.load(relaxed);
  s.patch = patch_.load(relaxed);
  s.writes = writes_.load(relaxed);
  s.recent_count = static_cast<std::size_t>(std::min<std::uint64_t>(s.writes, kRecentWrites));
  for (std::size_t k = 0; k < s.recent_count; ++k)
    s.recent[k] = recent_[(s.writes - 1 - k) % kRecentWrites].load(relaxed);
  return s;
}

// The render thread's side. The clock is called on every write while one is set, so that the
// time of every halt is exact; the clock is expected to be a running total.
double RunControl::publish_time() {
  if (!clock_) return 0;
  const double now = clock_();
  emulated_.store(now, relaxed);
  return now;
}

// Where the render thread stands now (its fields of a Stop).
Stop RunControl::here() const {
  Stop s;
  s.writes = writes_.load(relaxed);
  if (clock_) s.emulated_seconds = emulated_.load(relaxed);
  s.band = band_.load(relaxed);
  s.patch = patch_.load(relaxed);
  return s;
}

void RunControl::before_write(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word) {
  const std::uint64_t n = writes_.load(relaxed);
  if (attention_.load(std::memory_order_acquire)) {
    std::unique_lock lock(mutex_);
    met_render_thread();
    const double now = publish_time();
    Stop where = here();
    where.at_write = true, where.address = address, where.old_word = old_word, where.new_word = new_word;
    // Checked even when already paused, so that a watch on the write it halts before is named.
    if (n >= pause_after_writes_) {
      pause_after_writes_ = UINT64_MAX;
      pause_with(Stop::Kind::writes);
    } else if (watch_hit(address, old_word, new_word, where)) {
      pause_with(Stop::Kind::watch);
    } else if (time_reached(now)) {
      where.break_seconds = *break_seconds_;
      break_seconds_.reset();  // once: a resumed machine goes on
      pause_with(Stop::Kind::time);
    }
    wait_while_paused(lock, where);
    pace(lock, where);
  } else {
    publish_time();
  }
  // Only this thread writes these; the viewer reads them (possibly a little stale).
  recent_[n % kRecentWrites].store(address, relaxed);
  writes_.store(n + 1, std::memory_order_release);
}

// What before_write does for each word of a run when nothing needs attention, done once.
void RunControl::before_write_run(ByteAddress first, std::size_t words) {
  publish_time();
  const std::uint64_t n = writes_.load(relaxed);
  for (std::size_t k = words - std::min(words, kRecentWrites); k < words; ++k)
    recent_[(n + k) % kRecentWrites].store(first + 2 * static_cast<ByteAddress>(k), relaxed);
  writes_.store(n + words, std::memory_order_release);
}

bool RunControl::watch_hit(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word, Stop& where) const {
  for (const Watch& w : watches_) {
    if (address < w.first || address > w.last) continue;
    if (w.kind == Watch::Kind::write || old_word != new_word) {
      where.watch = w;
      return true;
    }
  }
  return false;
}

bool RunControl::time_reached(double now) const {
  return clock_ && break_seconds_ && now >= *break_seconds_;
}

// Halts the render thread while the machine is paused, saying where it stands.
void RunControl::wait_while_paused(std::unique_lock<std::mutex>& lock, const Stop& where) {
  if (state_ == RunState::paused && !stop_requested_) {
    const std::uint64_t sequence = stop_.sequence + 1;
    stop_ = where;
    stop_.kind = pause_kind_;
    stop_.sequence = sequence;
    halted_ = true;
    wake_.notify_all();  // a pause() waiting for the halt
    lock.unlock();
    notify_halt();
    lock.lock();
    wake_.wait(lock, [this] { return state_ != RunState::paused || stop_requested_; });
    halted_ = false;
  }
  if (stop_requested_) throw RenderStopped();
}

double RunControl::real_now() const {
  if (real_seconds_) return real_seconds_();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Seconds of real time the machine must wait so that its work since the pace's origin (word
// writes at the chosen rate, or emulated time at the chosen multiple) does not run ahead.
double RunControl::pace_wait() {
  if (pace_restart_) {
    pace_restart_ = false;
    pace_start_real_ = real_now();
    pace_start_writes_ = writes_.load(relaxed);
    pace_start_emulated_ = emulated_.load(relaxed);
  }
  const double elapsed = real_now() - pace_start_real_;
  if (rate_ > 0) {
    const double ahead = static_cast<double>(writes_.load(relaxed) - pace_start_writes_) - rate_ * elapsed;
    return ahead < 1 ? 0 : ahead / rate_;
  }
  if (pace_1976_ > 0) {
    const double ahead = (emulated_.load(relaxed) - pace_start_emulated_) / pace_1976_ - elapsed;
    return std::max(ahead, 0.0);
  }
  return 0;
}

// Holds the machine back to the chosen pace, re-checking at least every kLongestPaceWait.
void RunControl::pace(std::unique_lock<std::mutex>& lock, const Stop& where) {
  for (double wait = pace_wait(); wait > 0; wait = pace_wait()) {
    held_by_pace_ = true;
    wake_.wait_for(lock, std::chrono::duration<double>(std::clamp(wait, kShortestPaceWait, kLongestPaceWait)));
    held_by_pace_ = false;
    if (stop_requested_) throw RenderStopped();
    wait_while_paused(lock, where);
  }
}

void RunControl::before_band(int band) {
  band_.store(band, relaxed);
  patch_.store(-1, relaxed);
  publish_time();
}

void RunControl::before_patch(std::size_t patch) {
  patch_.store(static_cast<std::int64_t>(patch), relaxed);
  std::unique_lock lock(mutex_);
  met_render_thread();
  const double now = publish_time();
  Stop where = here();
  if (pause_at_next_patch_) {
    pause_at_next_patch_ = false;
    pause_with(Stop::Kind::patch);
  } else if (time_reached(now)) {
    where.break_seconds = *break_seconds_;
    break_seconds_.reset();
    pause_with(Stop::Kind::time);
  }
  wait_while_paused(lock, where);
  pace(lock, where);
}

void RunControl::finish(RunState how, const std::string& error) {
  {
    std::lock_guard lock(mutex_);
    state_ = how;
    error_ = error;
    update_attention();
  }
  wake_.notify_all();  // a pause() waiting for a halt that will not come
  notify_halt();
}

}  // namespace fb76
