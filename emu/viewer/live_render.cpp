#include "emu/viewer/live_render.hpp"

#include <iostream>

#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

LiveRender::LiveRender(std::filesystem::path scene, const BandLayout& layout, Memory& memory, RunControl& control,
                       RenderOverrides overrides)
    : path_(std::move(scene)), layout_(layout), memory_(memory), control_(control), overrides_(overrides),
      watch_(path_) {
  adopt(read_reporting(path_));
  memory_.set_monitor(&control_);
  control_.set_clock([job = job_] { return *job ? (*job)->emulated_seconds() : 0.0; });
}

LiveRender::~LiveRender() { stop(); }

Scene LiveRender::read_reporting(const std::filesystem::path& path) const {
  Scene scene = read_scene(path);
  for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
  overrides_.apply(scene);
  return scene;
}

// Only while no render thread runs: it reads the scene.
void LiveRender::adopt(Scene scene) {
  scene_ = std::move(scene);
  depth_ = tight_depth_range(scene_, ScreenProjection(scene_.camera, layout_.width(), layout_.height()));
}

void LiveRender::start() {
  worker_ = std::thread([this] {
    JobHooks hooks;
    hooks.started = [job = job_](const LiveJob& j) { *job = j; };
    hooks.before_band = [this](int band) { control_.before_band(band); };
    hooks.render.before_patch = [this](std::size_t patch) { control_.before_patch(patch); };
    try {
      run_job(scene_, layout_, memory_, hooks);
      control_.finish(RunState::finished);
    } catch (const RenderStopped&) {
      control_.finish(RunState::stopped);
    } catch (const std::exception& e) {
      control_.finish(RunState::failed, e.what());
    }
  });
}

void LiveRender::stop() {
  if (!worker_.joinable()) return;
  control_.stop();
  worker_.join();
}

bool LiveRender::reload() {
  ++reloads_;
  watch_.take();  // before reading: a save while the scene is read is a change seen next time
  Scene fresh;
  try {
    fresh = read_reporting(path_);
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;  // the render (running or finished) and its memory stay as they are
  }
  error_.clear();
  stop();
  adopt(std::move(fresh));
  // A new job on the same machine: the power-on memory, the run control from write 0.
  for (WordIndex i = 0; i < memory_.size_words(); ++i) memory_.poke(i, 0);
  memory_.reset_counters();
  *job_ = std::nullopt;
  control_.restart();
  start();
  return true;
}

}  // namespace fb76
