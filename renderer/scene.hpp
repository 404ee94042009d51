// What a picture shows: a camera, one directional light with an ambient term, and objects made
// of bicubic patches already placed in the world; or, when the scene names models, a tree of
// instances of them (renderer/scene_tree.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/arithmetic.hpp"
#include "renderer/bezier_patch.hpp"
#include "renderer/camera.hpp"
#include "renderer/environment.hpp"
#include "renderer/subdivision_end.hpp"
#include "renderer/surface_texture.hpp"

namespace fb76 {

struct SceneObject {
  std::string name;                  // for messages: the patch file's name
  std::vector<BezierPatch> patches;  // in world coordinates
  Real shade = 1;                    // s in i = s T (L.N) + g (L'.N)^n + r E + ambient
  // The pattern T that scales s, if any (shared: scenes are copied, patterns are not).
  std::shared_ptr<const SurfaceTexture> texture;
  Real glossiness = 0;    // g, 0 to 1: the highlight's strength
  Real exponent = 60;     // n: the highlight's sharpness
  Real reflectivity = 0;  // r, 0 to 1: the share of the environment E reflected
};

struct Light {
  Vec3 direction{0, 0, 1};  // unit vector from the surface towards the light
  Real ambient = 0;
};

struct SceneTree;  // renderer/scene_tree.hpp

// How the renderer descends a scene tree (docs/hierarchy.md). A flat scene has no tree and
// ignores them.
struct DescentOptions {
  bool prune = true;  // skip a node whose bound misses the view volume or the band
  bool lod = true;    // draw a node whose bound projects under coarse_pixels as one patch
  Real coarse_pixels = 1;
  // Nodes visited and patches placed in one band at most: a tree of a few lines can stand for
  // 4^32 objects, so the descent is bounded like the subdivision (renderer/work_bound.hpp).
  std::uint64_t max_work_per_band = std::uint64_t{1} << 20;
};

struct Scene {
  Camera camera;
  Light light;
  std::vector<SceneObject> objects;  // empty when the scene has a tree: its objects are in it
  // The models and instances, if the scene defines any (shared: scenes are copied, trees are not).
  std::shared_ptr<const SceneTree> tree;
  DescentOptions descent;
  // Depth range of the 16-bit depth words; unset means "set tightly from the scene's bounds".
  std::optional<Real> near;
  std::optional<Real> far;
  std::optional<Environment> environment;  // what reflective objects mirror
  Arithmetic arith = Arithmetic::double_precision;  // of the subdivision ([render] arith)
  SubdivisionEnd subdivision = SubdivisionEnd::pixel;  // where it stops ([render] subdivision)
  std::vector<std::string> warnings;       // "file:line: warning: ..." for the user
};

}  // namespace fb76
