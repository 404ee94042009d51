#include "renderer/screen_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fb76 {

DepthMapping tight_depth_range(const Scene& scene, const ScreenProjection& projection) {
  Real lo = std::numeric_limits<Real>::max(), hi = std::numeric_limits<Real>::lowest();
  for (const SceneObject& object : scene.objects)
    for (const BezierPatch& patch : object.patches)
      for (const Vec3& p : patch.p) {
        const Real z = projection.eye_depth(p);
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
  if (scene.objects.empty()) lo = 0, hi = 1;
  // Evaluating the surface at an extreme control point (a corner) may round a hair beyond it:
  // pad the bounds by far less than a depth code so that such a point is not clipped.
  const Real pad = 1e-9 * (hi - lo + std::abs(hi) + std::abs(lo));
  DepthMapping d{scene.near.value_or(lo - pad), scene.far.value_or(hi + pad)};
  if (projection.projection() == Projection::perspective) {
    // Nothing at or behind the eye can be projected: keep near a little in front of it.
    const Real floor = std::max(d.far, Real(1)) * 1e-4;
    if (d.near < floor) d.near = floor;
  }
  if (!(d.far > d.near)) d.far = d.near + 1;  // a flat scene facing the eye: any range will do
  return d;
}

ScreenScene::ScreenScene(const Scene& scene_, int width_, int height_)
    : scene(scene_), width(width_), height(height_), projection(scene_.camera, width_, height_),
      depth(tight_depth_range(scene_, projection)) {
  for (const SceneObject& object : scene.objects) {
    for (const BezierPatch& patch : object.patches) {
      ScreenPatchEntry entry{&object, &patch, {}, std::numeric_limits<Real>::max(),
                             std::numeric_limits<Real>::lowest()};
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
      patches.push_back(entry);
    }
  }
}

DepthClip ScreenScene::clip() const {
  return {depth.near, depth.far, projection.projection() == Projection::perspective};
}

}  // namespace fb76
