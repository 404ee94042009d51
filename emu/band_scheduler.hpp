// The band program, the machine's job: render a picture band by band through the frame buffer
// (docs/memory-and-bands.md). For each band the planes are cleared, the band is rendered, and
// its words are spooled out to the film; at the end the finished 8-bit picture is loaded into
// the memory for display, two pixels a word. Every word goes through the frame buffer's
// Unibus device, and the address map says where each plane lies.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "emu/clock.hpp"
#include "emu/frame_buffer_device.hpp"
#include "emu/machine.hpp"
#include "framebuffer/band_layout.hpp"
#include "framebuffer/depth_mapping.hpp"
#include "framebuffer/film.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/scene.hpp"
#include "renderer/working_set.hpp"

namespace fb76 {

struct JobResult {
  Film film;
  DepthMapping depth;
  RenderStats stats;
  std::array<DeviceTransfers, kBusUses> transfers{};  // Unibus cycles at the device, by use
  EmulatedTime time;  // what the job took the 1976 machine (the clock and its cost table)
  std::vector<std::string> warnings;  // for the user (emu/job_warnings.hpp)
  WorkingSet working_set;  // of a scene tree: what the descent touched (renderer/working_set.hpp)
};

// What a job has done so far, readable on the render thread while it runs (for the clock).
struct LiveJob {
  const RenderStats* stats;
  const FrameBufferDevice* device;
  double emulated_seconds() const { return fb76::emulated_seconds(*stats, device->transfers()); }
};

// Ways to look at a job while it runs.
struct JobHooks {
  std::function<void(const LiveJob&)> started;  // on the render thread, before the first band
  RenderHooks render;
  std::function<void(int band)> before_band;  // before its planes are cleared
  // After a band is rendered, before it is spooled out.
  std::function<void(int band, const Memory& memory)> after_band;
};

// The memory must hold layout.memory_words() words (the Utah layout: exactly 256 KiB).
// `threads` host threads subdivide the patches (render_band): the machine's bus cycles and the
// picture are the same for any number.
JobResult run_job(const Scene& scene, const BandLayout& layout, Memory& memory,
                  const JobHooks& hooks = {}, unsigned threads = 1);

// The planes of one band, cleared through the device: depth to 65535 (farthest), intensity 0.
void clear_band(Machine& machine, RenderStats& stats);

}  // namespace fb76
