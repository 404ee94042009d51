// An independent double-precision reference for the renderer's tests: the surface seen through
// a point of the picture, found by ray-patch intersection (Newton's method on the ray equation
// P(u, v) = o + t d in world space). It shares no code with the renderer: its own camera rays,
// its own Bernstein evaluation, its own search for starting points.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/scene.hpp"

namespace fb76::test {

struct ReferenceHit {
  double eye_depth;   // distance along the view axis
  glm::dvec3 normal;  // unit, turned towards the viewer
  double cos_facing;  // normal . (unit vector to the eye)
  std::size_t patch;  // in scene order
  double u, v;
};

class ReferenceTracer {
 public:
  ReferenceTracer(const Scene& scene, int width, int height);

  // The nearest surface point seen at picture position (x, y) (pixel centres at +0.5), if any,
  // with eye depth in [near, far] when those are given.
  std::optional<ReferenceHit> trace(double x, double y) const;

 private:
  struct Seed {
    std::size_t patch;
    double u, v;
  };
  struct Ray {
    glm::dvec3 origin, direction;  // direction . forward = 1, so t is the eye depth
  };
  Ray ray(double x, double y) const;
  glm::dvec2 to_screen(const glm::dvec3& p) const;
  void add_seeds();

  const Scene& scene_;
  int width_, height_;
  glm::dvec3 forward_, right_, up_;
  double focal_;  // pixels per unit at unit depth (perspective) or per world unit (orthographic)
  std::vector<const BezierPatch*> patches_;
  std::vector<std::vector<Seed>> seeds_;  // per pixel
};

}  // namespace fb76::test
