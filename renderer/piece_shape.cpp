// The lanes of renderer/piece_shape.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with AVX2;
// renderer/CMakeLists.txt). tests/renderer/piece_shape_test.cpp compares each width with the
// loops of one point at a time.
#include "renderer/piece_shape.hpp"

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4);
constexpr int kHalves = 4 / kLanes;  // vectors to a row of four points

// --- The net's ranges: a vector holds E and W of one point (two lanes), or of two (four). ---

constexpr int kPoints = kLanes / 2;  // points a vector

// E and W of points k .. k + kPoints - 1, each 16 bytes read alone: the net was most often just
// written by a split, in 16-byte stores (lanes.hpp).
Lanes depths_of(const double* net, int k) {
#if FB76_LANE_WIDTH == 4
  return halves(net + 4 * k + 2, net + 4 * k + 6);
#else
  Lanes v;
  __builtin_memcpy(&v, net + 4 * k + 2, sizeof v);
  return v;
#endif
}

// std::min and std::max of the points in turn, as chains (points k, k + 4 kPoints, ...) each
// started at the first point and then joined: min(a, b) takes b only if b < a, so a point that is
// not a number is passed over unless it is the first, which then is every chain's.
NetRanges ranges(const double* net) {
  Lanes first;
#if FB76_LANE_WIDTH == 4
  first = halves(net + 2, net + 2);
#else
  first = depths_of(net, 0);
#endif
  Lanes low[4] = {first, first, first, first}, high[4] = {first, first, first, first};
  for (int k = 0; k < 16 / kPoints; ++k) {
    const Lanes p = depths_of(net, k * kPoints);
    low[k % 4] = min(low[k % 4], p), high[k % 4] = max(high[k % 4], p);
  }
  Lanes lo = min(min(low[0], low[1]), min(low[2], low[3]));
  Lanes hi = max(max(high[0], high[1]), max(high[2], high[3]));
#if FB76_LANE_WIDTH == 4
  // The odd points' lanes joined to the even points' (which hold the first point's).
  lo = min(lo, __builtin_shufflevector(lo, lo, 2, 3, 2, 3)), hi = max(hi, __builtin_shufflevector(hi, hi, 2, 3, 2, 3));
#endif
  // Adding +0 turns a zero bound into +0 and leaves any other number as it is.
  return {lo[0] + 0.0, hi[0] + 0.0, lo[1] + 0.0, hi[1] + 0.0};
}

// --- The screen points as rows and columns of the net, one point a lane. ---

// X (c = 0) or Y (c = 1) of points first, first + step, ... (kLanes of them), a lane each.
Lanes coordinate(const double* screen, int c, int first, int step) {
  if (step == 1) {  // consecutive points: two loads and a shuffle
    Lanes a, b;
    __builtin_memcpy(&a, screen + 2 * first, sizeof a);
    __builtin_memcpy(&b, screen + 2 * first + kLanes, sizeof b);
#if FB76_LANE_WIDTH == 4
    return c == 0 ? __builtin_shufflevector(a, b, 0, 2, 4, 6) : __builtin_shufflevector(a, b, 1, 3, 5, 7);
#else
    return c == 0 ? __builtin_shufflevector(a, b, 0, 2) : __builtin_shufflevector(a, b, 1, 3);
#endif
  }
  Lanes v;
  for (int l = 0; l < kLanes; ++l) v[l] = screen[2 * (first + l * step) + c];
  return v;
}

// Row i of the net (points 4i + j, lane j) or column i (points 4j + i, lane j), in kHalves
// vectors of X and of Y.
struct Line {
  Lanes x[kHalves], y[kHalves];
};
Line row(const double* screen, int i) {
  Line r;
  for (int h = 0; h < kHalves; ++h)
    r.x[h] = coordinate(screen, 0, 4 * i + h * kLanes, 1), r.y[h] = coordinate(screen, 1, 4 * i + h * kLanes, 1);
  return r;
}
Line column(const double* screen, int i) {
  Line r;
  for (int h = 0; h < kHalves; ++h)
    r.x[h] = coordinate(screen, 0, i + 4 * h * kLanes, 4), r.y[h] = coordinate(screen, 1, i + 4 * h * kLanes, 4);
  return r;
}
// b - a, lane by lane: the polygon's segments between two rows (along u) or two columns (along v).
Line segments(const Line& a, const Line& b) {
  Line d;
  for (int h = 0; h < kHalves; ++h) d.x[h] = b.x[h] - a.x[h], d.y[h] = b.y[h] - a.y[h];
  return d;
}

// j / 3 in lane j of half h: the t of the net's column j.
Lanes thirds(int h) {
  Lanes t;
  for (int l = 0; l < kLanes; ++l) t[l] = static_cast<double>(h * kLanes + l) / 3;
  return t;
}

struct Corners {
  double x0, y0, x3, y3, x12, y12, x15, y15;  // points 0, 3, 12 and 15: (s, t) = (0, 0), (0, 1), (1, 0), (1, 1)
};

// The farthest point of row i from the corners' bilinear map at (i/3, j/3), each coordinate's
// distance, each point's larger one kept where the running one is less (std::max's order: a
// point whose x is not a number is passed over).
void row_flatness(const Line& r, int i, const Corners& c, Lanes (&far)[kHalves]) {
  const double s = static_cast<double>(i) / 3, one_less_s = 1 - s;
  for (int h = 0; h < kHalves; ++h) {
    const Lanes t = thirds(h), one_less_t = 1.0 - t;
    const Lanes bx = one_less_s * (one_less_t * c.x0 + t * c.x3) + s * (one_less_t * c.x12 + t * c.x15);
    const Lanes by = one_less_s * (one_less_t * c.y0 + t * c.y3) + s * (one_less_t * c.y12 + t * c.y15);
    far[h] = max(far[h], max(abs(r.x[h] - bx), abs(r.y[h] - by)));
  }
}

ScanShape shape(const double* screen) {
  const auto at = [screen](int k, int c) { return screen[2 * k + c]; };
  const Corners c{at(0, 0), at(0, 1), at(3, 0), at(3, 1), at(12, 0), at(12, 1), at(15, 0), at(15, 1)};
  Line rows[4];
  Lanes far[kHalves] = {};
  for (int i = 0; i < 4; ++i) rows[i] = row(screen, i);
  for (int i = 0; i < 4; ++i) row_flatness(rows[i], i, c, far);
  ScanShape out{0, false};
  for (int h = 0; h < kHalves; ++h)
    for (int l = 0; l < kLanes; ++l) out.flatness = out.flatness < far[h][l] ? far[h][l] : out.flatness;

  // The mean directions U and V, their cross product and its sign, as the loop makes them.
  const double ux = ((c.x12 - c.x0) + c.x15) - c.x3, uy = ((c.y12 - c.y0) + c.y15) - c.y3;
  const double vx = ((c.x3 - c.x0) + c.x15) - c.x12, vy = ((c.y3 - c.y0) + c.y15) - c.y12;
  const double det = ux * vy - uy * vx;
  if (!(det > 0 || det < 0)) return out;
  const double sign = det > 0 ? 1 : -1;
  // Each edge along u, du = a U + b V, needs a > |b|; each along v the same with U and V swapped.
  Mask holds = Mask{} == Mask{};
  for (int i = 0; i < 3; ++i) {
    const Line du = segments(rows[i], rows[i + 1]), dv = segments(column(screen, i), column(screen, i + 1));
    for (int h = 0; h < kHalves; ++h) {
      holds &= sign * (du.x[h] * vy - du.y[h] * vx) > abs(ux * du.y[h] - uy * du.x[h]);
      holds &= sign * (ux * dv.y[h] - uy * dv.x[h]) > abs(dv.x[h] * vy - dv.y[h] * vx);
    }
  }
  out.folds_nowhere = !any(~holds);
  return out;
}

PolygonLengths lengths(const double* screen) {
  // The loop adds row k's three segments (k = 0 .. 3) in turn: along u the points k, k + 4, ...,
  // along v the points 4k, 4k + 1, ...; here segment m of every row is one line of lanes.
  double along_u[4][3], along_v[4][3];
  Line rows[4], columns[4];
  for (int i = 0; i < 4; ++i) rows[i] = row(screen, i), columns[i] = column(screen, i);
  for (int m = 0; m < 3; ++m) {
    const Line du = segments(rows[m], rows[m + 1]), dv = segments(columns[m], columns[m + 1]);
    for (int h = 0; h < kHalves; ++h) {
      const Lanes lu = abs(du.x[h]) + abs(du.y[h]), lv = abs(dv.x[h]) + abs(dv.y[h]);
      for (int l = 0; l < kLanes; ++l) along_u[h * kLanes + l][m] = lu[l], along_v[h * kLanes + l][m] = lv[l];
    }
  }
  PolygonLengths out{0, 0};
  for (int k = 0; k < 4; ++k)
    for (int m = 0; m < 3; ++m) out.u += along_u[k][m], out.v += along_v[k][m];
  return out;
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_SHAPE_AT_WIDTH_(name, width) name##_##width
#define FB76_SHAPE_AT_WIDTH_OF(name, width) FB76_SHAPE_AT_WIDTH_(name, width)
#define FB76_SHAPE_AT_WIDTH(name) FB76_SHAPE_AT_WIDTH_OF(name, FB76_LANE_WIDTH)

NetRanges FB76_SHAPE_AT_WIDTH(net_ranges)(const double* net) { return lanes::ranges(net); }
ScanShape FB76_SHAPE_AT_WIDTH(scan_shape)(const double* screen) { return lanes::shape(screen); }
PolygonLengths FB76_SHAPE_AT_WIDTH(polygon_lengths)(const double* screen) { return lanes::lengths(screen); }

#if FB76_LANE_WIDTH == 2
#ifndef FB76_HAVE_AVX2_LANES
NetRanges net_ranges_4(const double* net) { return net_ranges_2(net); }
ScanShape scan_shape_4(const double* screen) { return scan_shape_2(screen); }
PolygonLengths polygon_lengths_4(const double* screen) { return polygon_lengths_2(screen); }
#endif

NetRanges net_ranges(const double* net) { return avx2_lanes_available() ? net_ranges_4(net) : net_ranges_2(net); }
ScanShape scan_shape(const double* screen) {
  return avx2_lanes_available() ? scan_shape_4(screen) : scan_shape_2(screen);
}
PolygonLengths polygon_lengths(const double* screen) {
  return avx2_lanes_available() ? polygon_lengths_4(screen) : polygon_lengths_2(screen);
}
#endif

}  // namespace fb76
