#include "emu/viewer/orbit_render.hpp"

#include "emu/band_scheduler.hpp"

namespace fb76 {

OrbitRender::OrbitRender(Scene scene, const BandLayout& layout, Memory& memory, RunControl& control, unsigned threads)
    : scene_(std::move(scene)), orbit_(scene_), layout_(layout), memory_(memory), control_(control),
      threads_(threads) {
  memory_.set_monitor(&control_);
}

OrbitRender::~OrbitRender() { stop(); }

void OrbitRender::start() { worker_ = std::thread([this] { work(); }); }

void OrbitRender::request(const OrbitPose& pose) {
  std::lock_guard lock(mutex_);
  wanted_ = pose;
  ++wanted_sequence_;
  if (busy_) control_.stop();  // the job under way is of an older pose
  wake_.notify_all();
}

void OrbitRender::stop() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    if (busy_) control_.stop();
    wake_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
}

std::shared_ptr<const OrbitPicture> OrbitRender::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

bool OrbitRender::rendering() const {
  std::lock_guard lock(mutex_);
  return done_sequence_ != wanted_sequence_;
}

std::uint64_t OrbitRender::superseded() const {
  std::lock_guard lock(mutex_);
  return superseded_;
}

std::string OrbitRender::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void OrbitRender::set_on_picture(std::function<void()> wake) {
  std::lock_guard lock(on_picture_mutex_);
  on_picture_ = std::move(wake);
}

void OrbitRender::notify() {
  std::lock_guard lock(on_picture_mutex_);
  if (on_picture_) on_picture_();
}

void OrbitRender::work() {
  OrbitPose pose;
  std::uint64_t sequence = 0;
  while (take(pose, sequence)) render(pose, sequence);
}

// Waits for a pose not yet rendered and takes the newest. The run control is made ready for a
// new job under the same lock as `busy_` is set, so a request's stop can only reach this job.
bool OrbitRender::take(OrbitPose& pose, std::uint64_t& sequence) {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return quit_ || wanted_sequence_ != done_sequence_; });
  if (quit_) return false;
  pose = wanted_;
  sequence = wanted_sequence_;
  busy_ = true;
  control_.restart();
  return true;
}

void OrbitRender::render(const OrbitPose& pose, std::uint64_t sequence) {
  // A new job on the same machine, as fb76 render starts one: the power-on memory.
  for (WordIndex i = 0; i < memory_.size_words(); ++i) memory_.poke(i, 0);
  memory_.reset_counters();
  Scene moved = scene_;
  moved.camera = orbit_.camera(pose);
  JobHooks hooks;
  hooks.before_band = [this](int band) { control_.before_band(band); };
  hooks.render.before_patch = [this](std::size_t patch) { control_.before_patch(patch); };
  try {
    JobResult job = run_job(moved, layout_, memory_, hooks, threads_);
    auto picture = std::make_shared<OrbitPicture>();
    picture->pose = pose;
    picture->words.resize(memory_.size_words());
    for (WordIndex i = 0; i < memory_.size_words(); ++i) picture->words[i] = memory_.peek(i);
    picture->film = std::move(job.film);
    picture->depth = job.depth;
    picture->emulated_seconds = job.time.total().nominal;
    picture->host_seconds = job.stats.wall_seconds;
    control_.finish(RunState::finished);
    publish(std::move(picture), sequence, "");
  } catch (const RenderStopped&) {
    control_.finish(RunState::stopped);
    std::lock_guard lock(mutex_);
    busy_ = false;
    if (!quit_) ++superseded_;  // the loop takes the newer pose
  } catch (const std::exception& e) {
    control_.finish(RunState::failed, e.what());
    publish(nullptr, sequence, e.what());
  }
}

void OrbitRender::publish(std::shared_ptr<OrbitPicture> picture, std::uint64_t sequence, const std::string& error) {
  {
    std::lock_guard lock(mutex_);
    busy_ = false;
    done_sequence_ = sequence;
    error_ = error;
    if (picture) {
      picture->number = ++pictures_;
      latest_ = std::move(picture);
    }
  }
  notify();
}

}  // namespace fb76
