// What a subdivision hands the shading for each pixel centre it covers (renderer/subdivision.hpp):
// the pixel, the surface point's parameters and eye depth, the corners of its footprint, and for
// a scanned centre the surface point on screen.
#pragma once

#include <array>
#include <variant>

#include "renderer/real.hpp"

namespace fb76 {

// A surface point as a scanned piece's Newton leaves it: the net's homogeneous (X, Y, E) at the
// solution, and their derivatives along the piece's parameters s and t (along u and v, each
// scaled by the piece's size, which no direction sees). The projection maps them back to the
// world's point and normal (renderer/world_frame.hpp), so the shading need not evaluate the
// patch at the point again. (At Newton's last point, which the fragment's (u, v) clamp into the
// piece's square: they differ by no more than Newton's goal of 10^-9 pixel.)
struct ScreenFrame {
  Vec3 point, along_s, along_t;
};

// The offsets of a pixel's corners from its centre, in a fragment's order of corners.
inline constexpr std::array<Vec2, 4> kPixelCorners = {Vec2(-0.5, -0.5), Vec2(-0.5, 0.5), Vec2(0.5, -0.5),
                                                     Vec2(0.5, 0.5)};

struct Fragment {
  int x, y;        // the pixel whose centre is covered
  Real u, v;       // the patch parameters of the surface point seen at that centre
  Real eye_depth;  // its eye-space distance along the view axis
  // Four corners about the centre, in the order (u0, v0), (u0, v1), (u1, v0), (u1, v1): a leaf's
  // own, exact points of the surface; or a scanned centre's pixel's, at the parameters the
  // surface's derivatives at the centre give them (a first-order guess). The texture filter builds
  // its footprint from them (Blinn & Newell 1976), in (u, v) and on screen (corner_xy()).
  std::array<Vec2, 4> corner_uv;
  // Either the corners on screen (a leaf's), or, for a scanned centre in double precision, whose
  // corners on screen are its pixel's, the surface's point on screen: the shading has the world's
  // point and normal from it and need not evaluate the patch there. One or the other, so that a
  // fragment stays 176 bytes (it is written to memory and read back on two threads).
  std::variant<std::array<Vec2, 4>, ScreenFrame> on_screen;

  std::array<Vec2, 4> corner_xy() const {
    if (const auto* own = std::get_if<std::array<Vec2, 4>>(&on_screen)) return *own;
    const Vec2 c(x + 0.5, y + 0.5);
    return {c + kPixelCorners[0], c + kPixelCorners[1], c + kPixelCorners[2], c + kPixelCorners[3]};
  }
  const ScreenFrame* frame() const { return std::get_if<ScreenFrame>(&on_screen); }
};

}  // namespace fb76
