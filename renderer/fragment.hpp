// What a subdivision hands the shading for each pixel centre it covers (renderer/subdivision.hpp):
// the pixel, the surface point's parameters and eye depth, and the corners of its footprint: a
// leaf's own, or for a scanned centre its pixel's, with the surface's frame in the world.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <variant>

#include "renderer/float_ops.hpp"
#include "renderer/real.hpp"

namespace fb76 {

// How far a scanned centre's frame in the world went (renderer/world_frame.hpp): not tried (no
// map to the world was given), refused for a short tangent, refused as degenerate (the shading
// then evaluates the patch), or given.
enum class FrameEnd : std::uint8_t { none, short_tangent, degenerate, given };

// The offsets of a pixel's corners from its centre, in a fragment's order of corners.
inline constexpr std::array<Vec2, 4> kPixelCorners = {Vec2(-0.5, -0.5), Vec2(-0.5, 0.5), Vec2(0.5, -0.5),
                                                     Vec2(0.5, 0.5)};

// A leaf's corners, exact points of the surface: on screen, and in (u, v) the corners of its
// square of parameters, (u0, v0) and (u1, v1), of which the other two are made.
struct LeafCorners {
  std::array<Vec2, 4> xy;
  Vec2 uv0, uv1;
  std::array<Vec2, 4> uv() const { return {uv0, Vec2(uv0.x, uv1.y), Vec2(uv1.x, uv0.y), uv1}; }
};

// A scanned centre's corners in (u, v) as another arithmetic computed them (renderer/arith); on
// screen they are its pixel's (Fragment::corner_xy()).
struct PixelCorners {
  std::array<Vec2, 4> uv;
};

// A scanned centre: the world's point and unit normal there, as Newton's lanes found them from
// the surface's point and tangents on screen (where frame_end is given), and the screen's
// derivatives per unit of u and of v, which give its pixel's corners their (u, v) (a first-order
// guess) when a texture or a reflection asks for them (Fragment::corner_uv()): most fragments
// are shaded without, or not at all.
struct ScannedCentre {
  Vec3 position, normal;
  Vec2 ju, jv;
  FrameEnd frame_end;
};

struct alignas(16) Fragment {
  int x, y;        // the pixel whose centre is covered
  Real u, v;       // the patch parameters of the surface point seen at that centre
  Real eye_depth;  // its eye-space distance along the view axis
  // A leaf's corners, or a scanned centre's frame (in double precision; in another arithmetic a
  // scanned centre's corners are computed in it, and it comes with them). One of them, so that a
  // fragment stays small: 136 bytes of members, aligned to 144, a whole number of 16-byte vectors
  // (it is written to memory in those and read back on two threads, renderer/fragment_list.cpp).
  std::variant<LeafCorners, ScannedCentre, PixelCorners> shape;

  // Four corners about the centre, in the order (u0, v0), (u0, v1), (u1, v0), (u1, v1): a leaf's
  // own, exact points of the surface; or a scanned centre's pixel's, at the parameters the
  // surface's derivatives at the centre give them. The texture filter builds its footprint from
  // them (Blinn & Newell 1976), on screen and in (u, v).
  std::array<Vec2, 4> corner_xy() const {
    if (const auto* leaf = std::get_if<LeafCorners>(&shape)) return leaf->xy;
    const Vec2 c(x + 0.5, y + 0.5);
    return {c + kPixelCorners[0], c + kPixelCorners[1], c + kPixelCorners[2], c + kPixelCorners[3]};
  }
  // A scanned centre's are uv + J^-1 d for each corner's offset d on screen (with no area on
  // screen, every corner is the centre: a degenerate footprint). Opposite corners' offsets are
  // each other's negations, and in IEEE arithmetic so are their images (products by -1/2, a
  // difference and a quotient of negated operands round to the negated number): two quotients,
  // not four, and uv + (-o) is uv - o. Only the sign of a zero image can differ, which uv + 0
  // does not show (uv is never -0). Costs kCornerUvOps.
  std::array<Vec2, 4> corner_uv() const {
    if (const auto* leaf = std::get_if<LeafCorners>(&shape)) return leaf->uv();
    if (const auto* given = std::get_if<PixelCorners>(&shape)) return given->uv;
    const ScannedCentre& c = std::get<ScannedCentre>(shape);
    const Vec2 uv(u, v);
    const Real det = c.ju.x * c.jv.y - c.ju.y * c.jv.x;
    if (!(std::abs(det) > 0)) return {uv, uv, uv, uv};
    const auto offset = [&](Vec2 d) { return Vec2(c.jv.y * d.x - c.jv.x * d.y, c.ju.x * d.y - c.ju.y * d.x) / det; };
    const Vec2 a = offset(kPixelCorners[0]), b = offset(kPixelCorners[1]);  // [2] = -[1], [3] = -[0]
    return {uv + a, uv + b, uv - b, uv - a};
  }
  // What corner_uv() computes for a scanned centre: the determinant, and four corners.
  static constexpr FloatOps kCornerUvOps = FloatOps{.add = 1, .mul = 2} + 4 * FloatOps{.add = 6, .mul = 4, .div = 2};

  bool scanned() const { return std::holds_alternative<ScannedCentre>(shape); }
  const ScannedCentre* centre() const { return std::get_if<ScannedCentre>(&shape); }
};

// Every fragment crosses the memory twice on two threads: a larger one costs them time
// (docs/benchmarks-log.md, "Smaller fragments, helper threads kept, the bus's cycles inline").
static_assert(sizeof(Fragment) == 144);

}  // namespace fb76
