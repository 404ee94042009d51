// A scene made ready for one picture: every patch mapped to homogeneous screen coordinates
// once, the depth range fixed, and each patch's rows on screen known, so that a band can skip
// the patches that miss it before subdividing.
#pragma once

#include <vector>

#include "framebuffer/depth_mapping.hpp"
#include "renderer/camera.hpp"
#include "renderer/depth_range.hpp"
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
  // With the depth range chosen elsewhere and no patches yet: a scene tree's descent fills
  // `patches` band by band (renderer/scene_descent.hpp).
  ScreenScene(const Scene& scene, int width, int height, const DepthRange& range);

  const Scene& scene;
  int width, height;
  ScreenProjection projection;
  DepthRange depth_range;  // with the note of how it was chosen
  DepthMapping depth;
  std::vector<ScreenPatchEntry> patches;

  DepthClip clip() const;
};

// A world patch of an object mapped to the screen, with the rows its control points reach.
ScreenPatchEntry screen_patch_entry(const ScreenProjection& projection, const SceneObject& object,
                                    const BezierPatch& world);

// The mapping of choose_depth_range (renderer/depth_range.hpp).
DepthMapping tight_depth_range(const Scene& scene, const ScreenProjection& projection);

}  // namespace fb76
