// A bicubic Bezier patch P(u, v) = sum_i sum_j B_i(u) B_j(v) P[4i + j]: u picks the row of the
// 4x4 control net, v the column (the convention of the Newell teapot data).
#pragma once

#include <array>

#include "renderer/float_ops.hpp"
#include "renderer/real.hpp"

namespace fb76 {

// The cubic Bernstein basis and its derivative at t.
struct CubicBasis {
  explicit CubicBasis(Real t);
  std::array<Real, 4> b;
  std::array<Real, 4> db;
};

struct SurfacePoint {
  Vec3 position;
  Vec3 du;  // dP/du
  Vec3 dv;  // dP/dv
};

struct BezierPatch {
  std::array<Vec3, 16> p;

  // evaluate(): two bases, then along v each row's point and derivative (two sums of four
  // products a coordinate), and along u the point and the two derivatives from those (the same).
  static constexpr FloatOps kEvaluateOps = 2 * ops::kCubicBasis + 4 * 2 * 3 * FloatOps{.add = 3, .mul = 4} +
                                           3 * 3 * FloatOps{.add = 3, .mul = 4};
  // frame() on top of an evaluation: the cross product, three lengths, the scale and its test,
  // the division.
  static constexpr FloatOps kFrameOps =
      ops::kCross3 + 3 * ops::kLength3 + FloatOps{.add = 2, .mul = 2, .div = 3};

  const Vec3& at(int i, int j) const { return p[4 * i + j]; }
  SurfacePoint evaluate(Real u, Real v) const;
  // The unit normal dP/dv x dP/du (outward for the teapot data). Where the patch is degenerate
  // (a collapsed edge: the lid apex, the bottom centre) the normal is that of a point a tiny step
  // towards the patch's centre, which is the limit of the normal as the point is approached.
  Vec3 normal(Real u, Real v) const;
  // The point and its normal together, evaluating the patch once where it is not degenerate.
  struct Frame {
    Vec3 position, normal;
  };
  Frame frame(Real u, Real v) const;
  // The same, adding the operations it took to `tally`.
  Frame frame(Real u, Real v, FloatOps& tally) const;
  // frame() at four points, bit for bit, evaluated together in SIMD lanes
  // (renderer/patch_frames.hpp): a reflecting fragment's corners, or the centres of fragments.
  // Only the first `count` are counted (and taken): the others fill the lanes.
  std::array<Frame, 4> frames(const std::array<Vec2, 4>& uv, FloatOps& tally, int count = 4) const;
};

}  // namespace fb76
