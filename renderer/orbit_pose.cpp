#include "renderer/orbit_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace fb76 {

namespace {

Real radians(Real degrees) { return degrees * std::numbers::pi / 180; }

// Rodrigues' rotation of v about the unit axis k. An angle of 0 gives v exactly (cos 1, sin 0),
// so the zero pose is the scene's camera bit for bit.
Vec3 rotated(const Vec3& v, const Vec3& k, Real degrees) {
  const Real c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1 - c));
}

// The horizontal axis about which the elevation turns the arm towards the up vector.
Vec3 elevation_axis(const Vec3& arm, const Vec3& up) {
  Vec3 h = glm::cross(arm, up);
  if (glm::length(h) < 1e-12 * glm::length(arm)) h = glm::cross(Vec3(1, 0, 0), up);  // at a pole
  if (glm::length(h) < 1e-12) h = glm::cross(Vec3(0, 1, 0), up);
  return glm::normalize(h);
}

// How far the scene's control points reach from the look-at point (a tree's are not walked).
Real reach(const Scene& scene) {
  Real r = 0;
  for (const SceneObject& object : scene.objects)
    for (const BezierPatch& patch : object.patches)
      for (const Vec3& p : patch.p) r = std::max(r, glm::length(p - scene.camera.look_at));
  return r;
}

}  // namespace

Orbit::Orbit(const Scene& scene) : start_(scene.camera), up_(glm::normalize(scene.camera.up)) {
  const Vec3 arm = start_.eye - start_.look_at;
  const Real d = glm::length(arm);
  start_elevation_ = std::asin(std::clamp(glm::dot(arm / d, up_), Real(-1), Real(1))) * 180 / std::numbers::pi;
  // 5 % outside the control points' sphere keeps every point in front of the eye.
  const Real need = std::max(reach(scene), scene.near.value_or(0)) * 1.05 / d;
  min_distance_ = std::min(Real(1), std::max(Real(0.01), need));
}

OrbitPose Orbit::clamped(const OrbitPose& pose) const {
  OrbitPose p = pose;
  // Moved only when outside, so that a pose inside stays exactly as given (and clamping twice
  // gives the same numbers as once).
  const Real top = 90 - kPoleMarginDegrees;
  if (start_elevation_ + p.elevation_degrees > top) p.elevation_degrees = top - start_elevation_;
  if (start_elevation_ + p.elevation_degrees < -top) p.elevation_degrees = -top - start_elevation_;
  p.distance = std::clamp(p.distance, min_distance_, kMaxDistance);
  return p;
}

Camera Orbit::camera(const OrbitPose& pose) const {
  const OrbitPose p = clamped(pose);
  const Vec3 arm = start_.eye - start_.look_at;
  Vec3 moved = rotated(arm, elevation_axis(arm, up_), p.elevation_degrees);
  moved = rotated(moved, up_, p.azimuth_degrees) * p.distance;
  Camera c = start_;
  c.eye = start_.eye + (moved - arm);  // the zero pose adds exactly zero
  return c;
}

std::optional<OrbitPose> parse_orbit_pose(const std::string& text) {
  std::vector<Real> numbers;
  const char* at = text.c_str();
  while (true) {
    char* end = nullptr;
    const Real x = std::strtod(at, &end);
    if (end == at || !std::isfinite(x)) return std::nullopt;
    numbers.push_back(x);
    if (*end == '\0') break;
    if (*end != ',') return std::nullopt;
    at = end + 1;
  }
  if (numbers.size() < 2 || numbers.size() > 3) return std::nullopt;
  OrbitPose pose{numbers[0], numbers[1], numbers.size() == 3 ? numbers[2] : 1};
  if (!(pose.distance > 0)) return std::nullopt;
  return pose;
}

std::string orbit_pose_text(const OrbitPose& pose) {
  char text[96];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", pose.azimuth_degrees, pose.elevation_degrees, pose.distance);
  return text;
}

}  // namespace fb76
