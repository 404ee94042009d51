#include "renderer/camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fb76 {

ScreenProjection::ScreenProjection(const Camera& camera, int width, int height)
    : eye_(camera.eye), projection_(camera.projection) {
  const Vec3 f = glm::normalize(camera.look_at - camera.eye);
  const Vec3 r = glm::normalize(glm::cross(f, camera.up));
  const Vec3 u = glm::cross(r, f);
  forward_ = f;

  // Rows of the linear maps from the eye-relative point d = p - eye.
  const Real half_w = width / Real(2), half_h = height / Real(2);
  Vec4 row_x, row_y, row_e(f, -glm::dot(f, camera.eye)), row_w;
  if (camera.projection == Projection::perspective) {
    const Real focal = half_h / std::tan(camera.fov_degrees * std::numbers::pi / 360);
    // X = half_w * E + focal * (r.d);  Y = half_h * E - focal * (u.d);  W = E.
    row_x = half_w * row_e + focal * Vec4(r, -glm::dot(r, camera.eye));
    row_y = half_h * row_e - focal * Vec4(u, -glm::dot(u, camera.eye));
    row_w = row_e;
  } else {
    const Real scale = height / camera.ortho_height;
    row_x = Vec4(0, 0, 0, half_w) + scale * Vec4(r, -glm::dot(r, camera.eye));
    row_y = Vec4(0, 0, 0, half_h) - scale * Vec4(u, -glm::dot(u, camera.eye));
    row_w = Vec4(0, 0, 0, 1);
  }
  // GLM matrices are column-major: element [c][r].
  for (int c = 0; c < 4; ++c) {
    screen_from_world_[c][0] = row_x[c];
    screen_from_world_[c][1] = row_y[c];
    screen_from_world_[c][2] = row_e[c];
    screen_from_world_[c][3] = row_w[c];
  }
}

Vec3 ScreenProjection::to_viewer(const Vec3& p) const {
  if (projection_ == Projection::orthographic) return -forward_;
  return glm::normalize(eye_ - p);
}

}  // namespace fb76
