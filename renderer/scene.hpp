// What a picture shows: a camera, one directional light with an ambient term, and objects made
// of bicubic patches already placed in the world.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/arithmetic.hpp"
#include "renderer/bezier_patch.hpp"
#include "renderer/camera.hpp"
#include "renderer/environment.hpp"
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

struct Scene {
  Camera camera;
  Light light;
  std::vector<SceneObject> objects;
  // Depth range of the 16-bit depth words; unset means "set tightly from the scene's bounds".
  std::optional<Real> near;
  std::optional<Real> far;
  std::optional<Environment> environment;  // what reflective objects mirror
  Arithmetic arith = Arithmetic::double_precision;  // of the subdivision ([render] arith)
  std::vector<std::string> warnings;       // "file:line: warning: ..." for the user
};

}  // namespace fb76
