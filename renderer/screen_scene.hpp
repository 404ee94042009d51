// A scene made ready for one picture: every patch mapped to homogeneous screen coordinates
// once, the depth range fixed, and each patch's rows on screen known, so that a band can skip
// the patches that miss it before subdividing.
#pragma once

#include <vector>

#include "framebuffer/depth_mapping.hpp"
#include "renderer/camera.hpp"
#include "renderer/scene.hpp"
#include "renderer/subdivision.hpp"

namespace fb76 {

struct ScreenPatchEntry {
  const SceneObject* object;
  const BezierPatch* world;  // for normals and positions of the true surface
  ScreenPatch screen;
  Real y_min, y_max;         // screen rows its control points reach (all rows if behind the eye)
};

struct ScreenScene {
  ScreenScene(const Scene& scene, int width, int height);

  const Scene& scene;
  int width, height;
  ScreenProjection projection;
  DepthMapping depth;
  std::vector<ScreenPatchEntry> patches;

  DepthClip clip() const;
};

// The depth range set tightly from the scene: the eye depths of all control points (the
// surface lies in their convex hull), unless the scene gives near or far.
DepthMapping tight_depth_range(const Scene& scene, const ScreenProjection& projection);

}  // namespace fb76
