// Reflection of a surrounding environment (Blinn & Newell 1976, "Reflection in Curved
// Surfaces"): the mirror direction R = 2(N.V)N - V at every picture element, turned into polar
// angles and looked up in a latitude-longitude map, filtered like the texture.
//
// The map (docs/scene-format.md): azimuth along the abscissa, column 0 at azimuth -180 degrees
// (direction -X), the middle at 0 (+X), growing towards +Y; polar angle down the ordinate, row 0
// at the pole on the world's up axis (+Z), the last row at -Z. It repeats in azimuth and clamps
// at the poles.
#pragma once

#include <array>
#include <memory>

#include "renderer/float_ops.hpp"
#include "renderer/texture.hpp"
#include "renderer/texture_filter.hpp"

namespace fb76 {

enum class EnvironmentModel {
  infinite_sphere,  // the paper's: only the direction of R counts (every silhouette point reflects
                    // the direction opposite the eye)
  finite_sphere,    // its proposed correction: R is followed from the surface point to a sphere of
                    // finite radius, and the point it meets there decides what is seen
};

enum class ReflectionView {
  per_pixel,  // V from each surface point to the eye
  paper,      // V fixed along the view axis: the paper's Xr = 2XnZn, Yr = 2YnZn, Zr = 2Zn^2 - 1
};

struct Environment {
  std::shared_ptr<const Texture> map;
  FilterKind filter = FilterKind::pyramid;
  EnvironmentModel model = EnvironmentModel::infinite_sphere;
  ReflectionView view = ReflectionView::per_pixel;
  Vec3 centre{0, 0, 0};  // finite sphere only
  Real radius = 10;

  // The lat-long map's (s, t) in [0, 1]^2 of a direction: an ATAN2, a length, an ACOS, and
  // the scaling.
  static Vec2 latlong(const Vec3& direction);
  // Its t alone: the polar angle, scaled.
  static Real polar(const Vec3& direction);
  static constexpr FloatOps kLatlongOps = ops::kLength3 + FloatOps{.add = 3, .div = 3, .trig = 2};
  // The direction whose map entry is seen along the reflected ray from p in direction r.
  Vec3 seen_direction(const Vec3& p, const Vec3& r, FloatOps& tally) const;
  // The filtered map at a pixel: the direction seen at its centre, and those seen at the
  // fragment's four corners with their screen positions (the footprint comes from these
  // directions, never from differences of wrapped azimuths).
  Real sample(const Vec3& centre_direction, const std::array<Vec3, 4>& corner_directions,
              const std::array<Vec2, 4>& corner_xy, FilterStats& stats) const;
};

// R = 2(N.V)N - V for unit N and V.
inline Vec3 mirror_direction(const Vec3& n, const Vec3& v) { return 2 * glm::dot(n, v) * n - v; }
inline constexpr FloatOps kMirrorOps = ops::kDot3 + FloatOps{.add = 3, .mul = 4};

}  // namespace fb76
