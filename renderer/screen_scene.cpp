#include "renderer/screen_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/world_frame.hpp"

namespace fb76 {

DepthMapping tight_depth_range(const Scene& scene, const ScreenProjection& projection) {
  return choose_depth_range(scene, projection).mapping;
}

ScreenPatchEntry screen_patch_entry(const ScreenProjection& projection, const SceneObject& object,
                                    const BezierPatch& patch) {
  ScreenPatchEntry entry{&object, &patch, {}, std::numeric_limits<Real>::max(), std::numeric_limits<Real>::lowest()};
  bool behind = false;
  for (int k = 0; k < 16; ++k) {
    const Vec4 q = projection.apply(patch.p[k]);
    entry.screen.p[k] = q;
    if (!(q.w > 0)) {
      behind = true;
    } else {
      entry.y_min = std::min(entry.y_min, q.y / q.w);
      entry.y_max = std::max(entry.y_max, q.y / q.w);
    }
  }
  if (behind) {
    entry.y_min = std::numeric_limits<Real>::lowest();
    entry.y_max = std::numeric_limits<Real>::max();
  }
  return entry;
}

ScreenScene::ScreenScene(const Scene& scene_, int width_, int height_)
    : scene(scene_), width(width_), height(height_), projection(scene_.camera, width_, height_),
      depth_range(choose_depth_range(scene_, projection)), depth(depth_range.mapping) {
  for (const SceneObject& object : scene.objects)
    for (const BezierPatch& patch : object.patches) patches.push_back(screen_patch_entry(projection, object, patch));
}

ScreenScene::ScreenScene(const Scene& scene_, int width_, int height_, const DepthRange& range)
    : scene(scene_), width(width_), height(height_), projection(scene_.camera, width_, height_),
      depth_range(range), depth(depth_range.mapping) {}

DepthClip ScreenScene::clip() const {
  return {depth.near, depth.far, projection.projection() == Projection::perspective, true,
          WorldFrames(projection).lanes_map()};
}

}  // namespace fb76
