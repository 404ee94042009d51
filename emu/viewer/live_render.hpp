// A scene rendered live for the viewer: the render thread writing the memory through a run
// control, with the emulated 1976 clock, and its reload when the scene's files change (or on a
// key): the render is stopped, the scene read again and, when it reads, the memory cleared as
// at power-on and the scene rendered anew; when it does not, the memory keeps the last picture
// and the reload's error (file:line) is kept for the window to show.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "emu/band_scheduler.hpp"
#include "emu/run_control.hpp"
#include "emu/viewer/input_watch.hpp"
#include "framebuffer/band_layout.hpp"
#include "framebuffer/depth_mapping.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/render_overrides.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

class LiveRender {
 public:
  // Reads the scene (its errors propagate: the command reports them) and sets the clock. The
  // overrides replace the scene's own [render] choices, at every reload too.
  LiveRender(std::filesystem::path scene, const BandLayout& layout, Memory& memory, RunControl& control,
             RenderOverrides overrides = {});
  ~LiveRender();
  LiveRender(const LiveRender&) = delete;
  LiveRender& operator=(const LiveRender&) = delete;

  void start();
  // Ends the render at its next write and waits for its thread.
  void stop();

  bool inputs_changed() const { return watch_.changed(); }
  // True when the scene read and a new render started; false when it did not (error()).
  bool reload();
  // The last reload's error, empty when it read.
  const std::string& error() const { return error_; }
  int reloads() const { return reloads_; }
  const std::optional<DepthMapping>& depth() const { return depth_; }
  const std::filesystem::path& scene_path() const { return path_; }

 private:
  Scene read_reporting(const std::filesystem::path& path) const;
  void adopt(Scene scene);

  std::filesystem::path path_;
  BandLayout layout_;
  Memory& memory_;
  RunControl& control_;
  RenderOverrides overrides_;
  Scene scene_;
  std::optional<DepthMapping> depth_;
  // The job's running counts for the emulated clock: handed over when the job starts (on the
  // render thread, before its first bus cycle) and read by the run control on that thread only.
  std::shared_ptr<std::optional<LiveJob>> job_ = std::make_shared<std::optional<LiveJob>>();
  std::thread worker_;
  InputWatch watch_;
  std::string error_;
  int reloads_ = 0;
};

}  // namespace fb76
