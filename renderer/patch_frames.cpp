// The lanes of renderer/patch_frames.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). tests/renderer/patch_frames_test.cpp compares them with
// BezierPatch::frame.
#include "renderer/patch_frames.hpp"

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

// CubicBasis's numbers, with its operations in its order.
struct Basis {
  Lanes b[4], db[4];
  explicit Basis(Lanes t) {
    const Lanes s = 1.0 - t;
    b[0] = s * s * s, b[1] = 3.0 * t * s * s, b[2] = 3.0 * t * t * s, b[3] = t * t * t;
    db[0] = -3.0 * s * s, db[1] = 3.0 * s * s - 6.0 * t * s, db[2] = 6.0 * t * s - 3.0 * t * t, db[3] = 3.0 * t * t;
  }
};

Lanes weighted(const Lanes (&w)[4], const Lanes (&r)[4]) { return w[0] * r[0] + w[1] * r[1] + w[2] * r[2] + w[3] * r[3]; }

struct Vector {
  Lanes x, y, z;
};

Lanes length(const Vector& a) { return sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// Lanes [first, first + kLanes) of the four points: BezierPatch::evaluate along v, then along u
// (a coordinate at a time), then frame()'s cross product, lengths and test.
void frames_from(const PatchFramesIn& in, int first, PatchFramesOut& out) {
  // Loaded 16 bytes at a time, as BezierPatch::frames stores them (a store into each lane and a
  // read of them all would stall, as would a 32-byte read of two 16-byte stores).
  Lanes u, v;
#if FB76_LANE_WIDTH == 4
  u = halves(in.u + first, in.u + first + 2), v = halves(in.v + first, in.v + first + 2);
#else
  __builtin_memcpy(&u, in.u + first, sizeof u);
  __builtin_memcpy(&v, in.v + first, sizeof v);
#endif
  const Basis bu(u), bv(v);
  Lanes position[3], du[3], dv[3];
  for (int c = 0; c < 3; ++c) {
    Lanes along_v[4], slope_v[4];
    for (int i = 0; i < 4; ++i) {
      const double* row = in.net[c] + 4 * i;
      along_v[i] = bv.b[0] * row[0] + bv.b[1] * row[1] + bv.b[2] * row[2] + bv.b[3] * row[3];
      slope_v[i] = bv.db[0] * row[0] + bv.db[1] * row[1] + bv.db[2] * row[2] + bv.db[3] * row[3];
    }
    position[c] = weighted(bu.b, along_v), du[c] = weighted(bu.db, along_v), dv[c] = weighted(bu.b, slope_v);
  }
  // n = dP/dv x dP/du, as glm::cross(dv, du) computes it.
  const Vector n{dv[1] * du[2] - du[1] * dv[2], dv[2] * du[0] - du[2] * dv[0], dv[0] * du[1] - du[0] * dv[1]};
  const Lanes len = length(n);
  const Lanes scale = length({du[0], du[1], du[2]}) * length({dv[0], dv[1], dv[2]});
  const Mask good = (len > 1e-12 * scale) & (len > 0.0);
  const Lanes normal[3] = {n.x / len, n.y / len, n.z / len};
  for (int c = 0; c < 3; ++c) store(out.position[c] + first, position[c]), store(out.normal[c] + first, normal[c]);
  for (int k = 0; k < kLanes; ++k) out.degenerate[first + k] = good[k] == 0;
}

void frames(const PatchFramesIn& in, PatchFramesOut& out) {
  for (int first = 0; first < 4; first += kLanes) frames_from(in, first, out);
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_FRAMES_AT_WIDTH_(width) patch_frames_##width
#define FB76_FRAMES_AT_WIDTH(width) FB76_FRAMES_AT_WIDTH_(width)

void FB76_FRAMES_AT_WIDTH(FB76_LANE_WIDTH)(const PatchFramesIn& in, PatchFramesOut& out) { lanes::frames(in, out); }

#if FB76_LANE_WIDTH == 2
#ifndef FB76_HAVE_AVX2_LANES
void patch_frames_4(const PatchFramesIn& in, PatchFramesOut& out) { patch_frames_2(in, out); }
#endif

void patch_frames(const PatchFramesIn& in, PatchFramesOut& out) {
  avx2_lanes_available() ? patch_frames_4(in, out) : patch_frames_2(in, out);
}
#endif

}  // namespace fb76
