// The viewer's orbit (`fb76 view SCENE --orbit`): one render thread that renders the newest
// camera asked for through the memory (the whole job: every band, spooled, the display picture
// loaded), and keeps the last finished picture for the window. A camera asked for while a
// picture is being made stops the machine at its next word write (the write never happens) and
// the newest camera is rendered instead: cameras are never queued, so a drag never lags behind
// stale pictures. Idle, the thread waits and takes no time.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "emu/run_control.hpp"
#include "framebuffer/band_layout.hpp"
#include "framebuffer/depth_mapping.hpp"
#include "framebuffer/film.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/orbit_pose.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

// A finished picture of the orbit, as the memory held it when its job ended.
struct OrbitPicture {
  std::uint64_t number = 0;  // 1 for the first picture finished, 2 for the next...
  OrbitPose pose;
  std::vector<std::uint16_t> words;  // the memory's words: the display picture
  Film film{0, 0};                   // what the job spooled out, as fb76 render writes it
  DepthMapping depth;
  double emulated_seconds = 0;       // the 1976 time of the job (the clock's nominal total)
  double host_seconds = 0;           // the job's wall time on the host
};

class OrbitRender {
 public:
  // `threads` host threads subdivide (the same picture for any number).
  OrbitRender(Scene scene, const BandLayout& layout, Memory& memory, RunControl& control, unsigned threads = 1);
  ~OrbitRender();
  OrbitRender(const OrbitRender&) = delete;
  OrbitRender& operator=(const OrbitRender&) = delete;

  const Orbit& orbit() const { return orbit_; }
  const BandLayout& layout() const { return layout_; }

  // Starts the render thread; nothing is rendered until a pose is asked for.
  void start();
  // The newest camera: rendered next, and the picture being made, if of another pose, stopped.
  void request(const OrbitPose& pose);
  // Ends the render thread (a job under way stops at its next write) and waits for it.
  void stop();

  // The last finished picture, nullptr before the first.
  std::shared_ptr<const OrbitPicture> latest() const;
  // True while a pose asked for is not yet a finished picture.
  bool rendering() const;
  // Jobs stopped part-way for a newer camera.
  std::uint64_t superseded() const;
  // The last job's error, empty when it rendered (a camera that fails is not tried again).
  std::string error() const;
  // Called on the render thread after each finished picture (and failure), so that a window
  // waiting for events wakes; clear it (nullptr) before what it calls goes away.
  void set_on_picture(std::function<void()> wake);

 private:
  void work();
  bool take(OrbitPose& pose, std::uint64_t& sequence);
  void render(const OrbitPose& pose, std::uint64_t sequence);
  void publish(std::shared_ptr<OrbitPicture> picture, std::uint64_t sequence, const std::string& error);
  void notify();

  Scene scene_;
  Orbit orbit_;
  BandLayout layout_;
  Memory& memory_;
  RunControl& control_;
  unsigned threads_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  OrbitPose wanted_;
  std::uint64_t wanted_sequence_ = 0;  // of the newest request
  std::uint64_t done_sequence_ = 0;    // of the last request finished (or failed)
  bool busy_ = false;                  // a job is under way
  bool quit_ = false;
  std::uint64_t superseded_ = 0;
  std::uint64_t pictures_ = 0;
  std::shared_ptr<const OrbitPicture> latest_;
  std::string error_;
  std::mutex on_picture_mutex_;
  std::function<void()> on_picture_;
  std::thread worker_;
};

}  // namespace fb76
