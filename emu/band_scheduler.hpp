// The machine's job: render a picture band by band through the frame buffer memory
// (design.md section 3). For each band the planes are cleared, the band is rendered, and its
// words are spooled out to the film; at the end the finished 8-bit picture is loaded into the
// memory for display, two pixels a word.
#pragma once

#include <functional>

#include "framebuffer/band_layout.hpp"
#include "framebuffer/depth_mapping.hpp"
#include "framebuffer/film.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

struct JobResult {
  Film film;
  DepthMapping depth;
  RenderStats stats;
};

// Ways to look at a job while it runs.
struct JobHooks {
  RenderHooks render;
  std::function<void(int band)> before_band;  // before its planes are cleared
  // After a band is rendered, before it is spooled out.
  std::function<void(int band, const Memory& memory)> after_band;
};

// The memory must hold layout.memory_words() words (the Utah layout: exactly 256 KiB).
JobResult run_job(const Scene& scene, const BandLayout& layout, Memory& memory,
                  const JobHooks& hooks = {});

// The planes of one band, cleared through the bus: depth to 65535 (farthest), intensity to 0.
void clear_band(const BandLayout& layout, Memory& memory, RenderStats& stats);

}  // namespace fb76
