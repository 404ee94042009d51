// Renders one band of the picture into the frame buffer memory. Every depth test reads the
// depth word through the memory bus and every store writes the depth and intensity words
// through it (design.md section 1): the renderer holds no picture of its own.
#pragma once

#include <functional>

#include "framebuffer/band_layout.hpp"
#include "framebuffer/memory.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

// What one store wrote, for tests and tools that look over the renderer's shoulder.
struct StoredFragment {
  int x, y;           // pixel of the picture
  std::size_t patch;  // in scene order: the objects in turn, each one's patches in file order
  Real u, v;
  Vec3 normal;        // unit, turned towards the viewer: the one the shading used
  Real eye_depth;
  DepthWord depth;
  IntensityWord intensity;
};

// Ways to look over the renderer's shoulder (each may be empty). after_store is called for the
// fragments at pixel centres; objects whose texture uses Catmull's averaging are stored leaf by
// leaf instead (CatmullStore) and are not reported.
struct RenderHooks {
  std::function<void(const StoredFragment&)> after_store;  // after every store of a fragment
  std::function<void(std::size_t patch)> before_patch;     // before each patch is subdivided
};

// Assumes the band's planes hold what the caller wants tested against (normally cleared).
void render_band(const ScreenScene& scene, const BandLayout& layout, int band, Memory& memory,
                 RenderStats& stats, const RenderHooks& hooks = {});

}  // namespace fb76
