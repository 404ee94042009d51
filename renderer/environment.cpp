#include "renderer/environment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/texture_footprint.hpp"

namespace fb76 {

Vec2 Environment::latlong(const Vec3& d) {
  const Real azimuth = std::atan2(d.y, d.x);  // (-pi, pi]
  return {(azimuth + std::numbers::pi) / (2 * std::numbers::pi), polar(d)};
}

Real Environment::polar(const Vec3& d) {
  return std::acos(std::clamp(d.z / glm::length(d), Real(-1), Real(1))) / std::numbers::pi;  // of [0, pi]
}

// The offset from the centre, two dot products, the discriminant and its test; the root and
// its test; the point met.
constexpr FloatOps kSphereOps = ops::kDot3 + ops::kDot3 + FloatOps{.add = 6, .mul = 2};
constexpr FloatOps kSphereRootOps = FloatOps{.add = 5, .mul = 3, .sqrt = 1};

Vec3 Environment::seen_direction(const Vec3& p, const Vec3& r, FloatOps& tally) const {
  if (model == EnvironmentModel::infinite_sphere) return r;
  tally += kSphereOps;
  // The far intersection of p + k r (k > 0) with the sphere; from inside there is exactly one.
  const Vec3 o = p - centre;
  const Real b = glm::dot(o, r), c = glm::dot(o, o) - radius * radius;
  const Real disc = b * b - c;
  if (disc < 0) return r;  // outside and missing the sphere: as if infinitely far
  tally += kSphereRootOps;
  const Real k = -b + std::sqrt(disc);
  return k > 0 ? o + k * r : r;
}

Real Environment::sample(const Vec3& centre_direction, const std::array<Vec3, 4>& corners,
                         const std::array<Vec2, 4>& corner_xy, FilterStats& stats) const {
  // Of each corner: its turn from the centre (a cross and a dot of horizontal parts, an ATAN2,
  // the scaling) and its polar angle; and the clamp of the result.
  constexpr FloatOps kCornerTurnOps{.add = 3, .mul = 4, .div = 1, .trig = 1};
  stats.ops += kLatlongOps + 4 * (kCornerTurnOps + kLatlongOps) + ops::compares(2);
  const Vec2 c = latlong(centre_direction);
  // Each corner's azimuth relative to the centre's, from the angle between their horizontal
  // parts: continuous across the map's seam at -X.
  const Vec2 ch(centre_direction.x, centre_direction.y);
  std::array<Vec2, 4> corner_st;
  for (int k = 0; k < 4; ++k) {
    const Vec2 h(corners[k].x, corners[k].y);
    const Real turn = std::atan2(ch.x * h.y - ch.y * h.x, glm::dot(ch, h));
    corner_st[k] = Vec2(c.x + turn / (2 * std::numbers::pi), polar(corners[k]));
  }
  const Footprint f = footprint_from_corners(c, corner_xy, corner_st, stats.ops);
  return std::clamp(filter_texture(*map, f, filter, stats), Real(0), Real(1));
}

}  // namespace fb76
