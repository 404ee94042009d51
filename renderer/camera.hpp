// The camera (docs/scene-format.md): world right-handed with +Z up; eye, look-at point, up
// vector and vertical field of view; perspective by default, orthographic available.
#pragma once

#include "renderer/real.hpp"

namespace fb76 {

enum class Projection { perspective, orthographic };

struct Camera {
  Vec3 eye{0, -10, 0};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 0, 1};
  Real fov_degrees = 30;     // vertical, perspective only
  Real ortho_height = 5;     // world units across the picture's height, orthographic only
  Projection projection = Projection::perspective;
};

// Maps a world point p to homogeneous screen coordinates (X, Y, E, W):
//   screen x = X / W and y = Y / W in pixels, (0, 0) the top-left corner of the picture, pixel
//   (i, j) centred at (i + 0.5, j + 0.5), y growing downwards as the frame buffer scans;
//   E = the eye-space distance along the view axis (positive in front of the eye);
//   W = E for perspective, 1 for orthographic.
// Every component is linear in p, so a Bezier net maps to a rational net exactly.
class ScreenProjection {
 public:
  ScreenProjection(const Camera& camera, int width, int height);

  Vec4 apply(const Vec3& p) const { return screen_from_world_ * Vec4(p, 1); }
  // The map apply() multiplies by: rows X, Y, E, W.
  const Mat4& screen_from_world() const { return screen_from_world_; }
  // Eye-space distance along the view axis.
  Real eye_depth(const Vec3& p) const { return glm::dot(forward_, p - eye_); }
  // Unit vector from p towards the viewer.
  Vec3 to_viewer(const Vec3& p) const;
  Projection projection() const { return projection_; }
  // Unit vector along the view axis, from the eye into the scene.
  const Vec3& forward() const { return forward_; }

 private:
  Mat4 screen_from_world_;
  Vec3 eye_;
  Vec3 forward_;
  Projection projection_;
};

}  // namespace fb76
