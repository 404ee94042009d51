// The depth range of a picture: the eye depths [near, far] that the 16-bit depth word spans
// (docs/memory-and-bands.md). Set tightly from the scene unless the scene gives near or far, and said
// when it had to be chosen for the user.
#pragma once

#include <functional>
#include <string>

#include "framebuffer/depth_mapping.hpp"
#include "renderer/camera.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

struct DepthRange {
  DepthMapping mapping;
  std::string note;  // why the range is not what the scene's points or its near/far give; or empty
};

// From the eye depths of all control points (the surface lies in their convex hull), unless the
// scene gives near or far. Where control points lie at or behind the eye under perspective, an
// automatic near is put just in front of it (far x kNearOfFar: depth is linear, so a small near
// costs no precision) and the note says so. A range that is not finite (coordinates beyond what
// double arithmetic can hold) is an error.
DepthRange choose_depth_range(const Scene& scene, const ScreenProjection& projection);

// The same for a scene whose patches are given by a walk (a scene tree: every placed patch, with
// the object it belongs to), for which scene.objects is empty.
using PatchVisit = std::function<void(const SceneObject& object, const BezierPatch& world)>;
using PatchWalk = std::function<void(const PatchVisit& visit)>;
DepthRange choose_depth_range(const Scene& scene, const ScreenProjection& projection, const PatchWalk& walk);

inline constexpr double kNearOfFar = 1e-6;

}  // namespace fb76
