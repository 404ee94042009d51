// The world's point and unit normal of a surface point known on screen (a scanned centre's, as
// its piece's Newton leaves it), without evaluating the patch there again.
//
// The projection's rows X, Y and E are an invertible affine map of the world point in either
// projection: (X, Y, E) = M p + a (E is the eye depth; perspective divides by W = E, the
// orthographic projection by W = 1, neither of which this needs). So p = M^-1 ((X, Y, E) - a),
// and the tangents along the piece's parameters map by M^-1 alone: they are dP/du and dP/dv,
// each scaled by the piece's size. The normal is then BezierPatch::frame's, dP/dv x dP/du
// normalized, and it is refused where frame() would find the point degenerate (a collapsed edge,
// where frame() steps towards the patch's centre) or where a tangent is so short that rounding
// could have made it: the shading then evaluates the patch.
//
// The numbers are the patch's own to rounding, not bit for bit: the piece's net is the patch's
// projected net split to the piece, and its sums run in another order.
#pragma once

#include "renderer/bezier_patch.hpp"
#include "renderer/camera.hpp"
#include "renderer/float_ops.hpp"
#include "renderer/fragment.hpp"
#include "renderer/real.hpp"
#include "renderer/world_map.hpp"

namespace fb76 {

// A surface point as a scanned piece's Newton leaves it: the net's homogeneous (X, Y, E) at the
// solution, and their derivatives along the piece's parameters s and t (along u and v, each
// scaled by the piece's size, which no direction sees). WorldFrames::at maps them back to the
// world's point and normal, as Newton's lanes do for a scanned piece's centres, so that the
// shading need not evaluate the patch at the point again. (At Newton's last point, which the
// fragment's (u, v) clamp into the piece's square: they differ by no more than Newton's goal of
// 10^-9 pixel.)
struct ScreenFrame {
  Vec3 point, along_s, along_t;
};

class WorldFrames {
 public:
  explicit WorldFrames(const ScreenProjection& projection);
  // From Newton's lanes' map, with its bounds.
  explicit WorldFrames(const WorldMapIn& map);

  // Tangents shorter than this much of the point's length (in screen numbers) are refused: a
  // scanned piece's are about 10^-3 of it, rounding leaves about 10^-15. (In the orthographic
  // projection E is in world units and may be far larger than X and Y: a tangent is then refused
  // sooner, and the patch evaluated, which is slower but never wrong.)
  static constexpr Real kTangentFloor = 1e-6;
  // The normal is refused where its squared length is under this much of the tangents' squared
  // lengths' product (BezierPatch::frame's test, on squares).
  static constexpr Real kDegenerate = 1e-24;
  // What at() computes, in the order it may stop: the tangents' test (three squared lengths, the
  // floor, two compares); the two tangents each a 3 x 3 product, the normal's cross product,
  // three squared lengths and the degenerate test (two products, two compares); the point (its
  // offset, a 3 x 3 product), a square root, a reciprocal and the normal's scaling.
  static constexpr FloatOps kTangentTestOps = 3 * ops::kDot3 + FloatOps{.mul = 1} + ops::compares(2);
  static constexpr FloatOps kNormalTestOps =
      2 * FloatOps{.add = 6, .mul = 9} + ops::kCross3 + 3 * ops::kDot3 + FloatOps{.mul = 2} + ops::compares(2);
  static constexpr FloatOps kPointOps = FloatOps{.add = 9, .mul = 9} + FloatOps{.mul = 3, .div = 1, .sqrt = 1};
  static constexpr FloatOps kOps = kTangentTestOps + kNormalTestOps + kPointOps;
  // What it took to end so.
  static constexpr FloatOps ops_to(FrameEnd end) {
    switch (end) {
      case FrameEnd::none: return {};
      case FrameEnd::short_tangent: return kTangentTestOps;
      case FrameEnd::degenerate: return kTangentTestOps + kNormalTestOps;
      case FrameEnd::given: return kOps;
    }
    return {};
  }

  // Into `out`, where it gives the frame (`out` is left as it was otherwise). One point at a
  // time: Newton's lanes compute the same numbers for a scanned piece's centres, several at once
  // (renderer/newton_lanes.hpp), and the tests hold them to these.
  FrameEnd at(const ScreenFrame& f, BezierPatch::Frame& out) const;

  // M^-1 and a, with the tests' bounds, for Newton's lanes.
  WorldMapIn lanes_map() const;

 private:
  glm::mat<3, 3, Real> world_from_screen_;  // M^-1
  Vec3 offset_;                             // a
  Real tangent_floor_ = kTangentFloor, degenerate_ = kDegenerate;  // a map's own where made from one
};

}  // namespace fb76
