// Renders one band of the picture into the frame buffer memory. Every depth test reads the
// depth word through the memory bus and every store writes the depth and intensity words
// through it (design.md section 1): the renderer holds no picture of its own.
#pragma once

#include "framebuffer/band_layout.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

// Assumes the band's planes hold what the caller wants tested against (normally cleared).
void render_band(const ScreenScene& scene, const BandLayout& layout, int band, Memory& memory,
                 RenderStats& stats);

}  // namespace fb76
