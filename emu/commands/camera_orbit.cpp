#include "emu/commands/camera_orbit.hpp"

#include <cmath>
#include <numbers>

namespace fb76 {

Camera orbit_camera(const Camera& camera, int frame, int frames) {
  const Real angle = 2 * std::numbers::pi * frame / frames;
  const Vec3 arm = camera.eye - camera.look_at;
  const Real c = std::cos(angle), s = std::sin(angle);
  Camera moved = camera;
  moved.eye = camera.look_at + Vec3(c * arm.x - s * arm.y, s * arm.x + c * arm.y, arm.z);
  moved.up = Vec3(c * camera.up.x - s * camera.up.y, s * camera.up.x + c * camera.up.y, camera.up.z);
  return moved;
}

}  // namespace fb76
