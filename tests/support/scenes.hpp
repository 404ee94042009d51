// Small scenes built in code for the renderer's tests.
#pragma once

#include <filesystem>
#include <functional>

#include "renderer/scene.hpp"

namespace fb76::test {

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(FB76_SOURCE_DIR) / "fixtures" / name;
}

// A flat patch on the plane z = 0 whose control point (i, j) is at corner + f(i/3) * edge_u +
// g(j/3) * edge_v; f and g default to the identity (a uniform, bilinear parametrization).
inline BezierPatch flat_patch(Vec3 corner, Vec3 edge_u, Vec3 edge_v,
                              const std::function<Real(Real)>& f = [](Real t) { return t; },
                              const std::function<Real(Real)>& g = [](Real t) { return t; }) {
  BezierPatch patch;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) patch.p[4 * i + j] = corner + f(i / Real(3)) * edge_u + g(j / Real(3)) * edge_v;
  return patch;
}

// An orthographic camera looking along +z at the plane z = 0 with one world unit per pixel and
// world (x, y) = (0, 0) at the picture's top-left corner, y pointing down the picture.
inline Camera pixel_camera(int width = 512, int height = 512) {
  Camera c;
  c.projection = Projection::orthographic;
  c.ortho_height = height;
  c.eye = Vec3(width / 2.0, height / 2.0, -10);
  c.look_at = Vec3(width / 2.0, height / 2.0, 0);
  c.up = Vec3(0, -1, 0);
  return c;
}

inline Scene scene_of(const Camera& camera, std::vector<BezierPatch> patches) {
  Scene s;
  s.camera = camera;
  s.light = Light{Vec3(0, 0, 1), 0.1};
  s.objects.push_back(SceneObject{"test", std::move(patches), 0.8, nullptr});
  return s;
}

}  // namespace fb76::test
