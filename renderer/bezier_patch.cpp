#include "renderer/bezier_patch.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "renderer/patch_frames.hpp"

namespace fb76 {

CubicBasis::CubicBasis(Real t) {
  const Real s = 1 - t;
  b = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
  db = {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t};
}

SurfacePoint BezierPatch::evaluate(Real u, Real v) const {
  const CubicBasis bu(u), bv(v);
  // Along v first, each row of the net its point and its derivative, then along u.
  Vec3 along_v[4], slope_v[4];
  for (int i = 0; i < 4; ++i) {
    along_v[i] = bv.b[0] * at(i, 0) + bv.b[1] * at(i, 1) + bv.b[2] * at(i, 2) + bv.b[3] * at(i, 3);
    slope_v[i] = bv.db[0] * at(i, 0) + bv.db[1] * at(i, 1) + bv.db[2] * at(i, 2) + bv.db[3] * at(i, 3);
  }
  const auto along_u = [](const std::array<Real, 4>& w, const Vec3 (&r)[4]) {
    return w[0] * r[0] + w[1] * r[1] + w[2] * r[2] + w[3] * r[3];
  };
  return {along_u(bu.b, along_v), along_u(bu.db, along_v), along_u(bu.b, slope_v)};
}

Vec3 BezierPatch::normal(Real u, Real v) const { return frame(u, v).normal; }

BezierPatch::Frame BezierPatch::frame(Real u, Real v) const {
  FloatOps ignored;
  return frame(u, v, ignored);
}

BezierPatch::Frame BezierPatch::frame(Real u, Real v, FloatOps& tally) const {
  // A step of 1e-7 in parameter moves the point by about 1e-7 of the patch size: far below a
  // pixel, far above rounding.
  constexpr Real kStep = 1e-7;
  const SurfacePoint at = evaluate(u, v);
  tally += kEvaluateOps;
  SurfacePoint sp = at;
  for (int attempt = 0; attempt < 2; ++attempt) {
    tally += kFrameOps;
    const Vec3 n = glm::cross(sp.dv, sp.du);
    const Real len = glm::length(n);
    const Real scale = glm::length(sp.du) * glm::length(sp.dv);
    if (len > 1e-12 * scale && len > 0) return {at.position, n / len};
    u += (u < 0.5 ? kStep : -kStep);
    v += (v < 0.5 ? kStep : -kStep);
    sp = evaluate(u, v);
    tally += kEvaluateOps + ops::compares(2) + FloatOps{.add = 2};
  }
  return {at.position, Vec3(0, 0, 0)};  // the whole patch is degenerate: no direction is better
}

std::array<BezierPatch::Frame, 4> BezierPatch::frames(const std::array<Vec2, 4>& uv, FloatOps& tally,
                                                     int count) const {
  if (count < 1 || count > 4) throw std::invalid_argument("BezierPatch::frames: 1 to 4 points are counted");
  PatchFramesIn in;
  for (int k = 0; k < 16; ++k)
    for (int c = 0; c < 3; ++c) in.net[c][k] = p[k][c];
  // Two points' parameters a 16-byte store, which the lanes' loads of 16 bytes take forwarded
  // (renderer/patch_frames.cpp); a load over two 8-byte stores waits for them to reach the cache.
  using Pair = double __attribute__((vector_size(16)));
  for (int k = 0; k < 4; k += 2) {
    const Pair u{uv[k].x, uv[k + 1].x}, v{uv[k].y, uv[k + 1].y};
    std::memcpy(in.u + k, &u, sizeof u);
    std::memcpy(in.v + k, &v, sizeof v);
  }
  PatchFramesOut out;
  patch_frames(in, out);
  std::array<Frame, 4> f{};
  for (int k = 0; k < count; ++k) {
    if (out.degenerate[k]) {
      f[k] = frame(uv[k].x, uv[k].y, tally);
      continue;
    }
    tally += kEvaluateOps + kFrameOps;
    f[k] = {Vec3(out.position[0][k], out.position[1][k], out.position[2][k]),
            Vec3(out.normal[0][k], out.normal[1][k], out.normal[2][k])};
  }
  return f;
}

}  // namespace fb76
