// Clark's recursive descent (Clark 1976; docs/hierarchy.md), per band: from the root, each
// instance's bound is carried to the screen; a node whose bound misses the view volume or the
// band is pruned with its whole subtree; one whose bound projects under DescentOptions's
// coarse size is drawn as one patch (its model's largest, which lies inside that sub-pixel
// bound); otherwise it is opened. An opened patch model hands its patches, placed in the world,
// to the band's subdivision (render_band): Catmull's subdivision is the last levels of the same
// descent. Each patch is placed, projected and drawn as the descent reaches it, so a band holds
// one placed patch at a time, however large the scene. With LOD off the band gets exactly the patches of the flat scene that can reach it,
// in the same order and the same numbers, so the picture is the flat loop's bit for bit.
//
// The recursion is as deep as the tree, which finish_tree bounds by kMaxNesting.
#pragma once

#include "framebuffer/band_layout.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/scene_tree.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/working_set.hpp"

namespace fb76 {

inline constexpr std::uint64_t kExactDepthPatches = std::uint64_t{1} << 22;

class SceneDescent {
 public:
  // The scene must have a tree. The depth range is the flat scene's (every placed control
  // point), unless the scene gives both near and far: then no walk over the tree is needed; or
  // unless the tree stands for more than kExactDepthPatches patches: then it is the range of the
  // root's bound (conservative, and LOD off is then no longer the flat loop's bit for bit).
  SceneDescent(const Scene& scene, int width, int height);

  const DepthRange& depth_range() const { return screen_.depth_range; }
  const DepthMapping& depth() const { return screen_.depth; }

  // As render_band (renderer/band_renderer.hpp); the patch numbers the hooks see are those of
  // the band's own list.
  void render_band(const BandLayout& layout, int band, FrameBufferPort& port, RenderStats& stats,
                   const RenderHooks& hooks = {});

  // What the bands rendered so far touched.
  WorkingSet working_set() const { return touched_.result(); }

 private:
  struct Footprint {
    bool misses = false;  // outside the view volume or the band
    bool coarse = false;  // projects under the coarse size
  };
  Footprint footprint(const Bound& bound, const WorldPlacement& where, RenderStats& stats) const;
  void visit(std::uint32_t model, const WorldPlacement& where, int level, std::uint64_t path, RenderStats& stats);
  void hand(std::uint32_t model, std::uint32_t patch, const WorldPlacement& where, RenderStats& stats);

  const Scene& scene_;
  const SceneTree& tree_;
  ScreenScene screen_;            // projection and depth; no patches: each is drawn as it is made
  BandPatches* band_ = nullptr;   // the band being drawn
  std::size_t handed_ = 0;        // patches handed to it so far (their number for the hooks)
  std::uint64_t work_ = 0;        // nodes visited and patches placed in the band so far
  Real band_top_ = 0, band_bottom_ = 0;
  WorkingSetRecorder touched_;
};

}  // namespace fb76
