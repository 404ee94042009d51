// What a visit of the subdivision measures of a piece (renderer/subdivision.cpp), in SIMD lanes:
// the range of its net's E and W, the two tests of the direct scan (how far the control points
// lie from the bilinear map of the corners, and whether the control polygon's edges rule out a
// fold), and the control polygon's lengths along u and v that choose the axis of a split.
// Written one control point after another these were chains of dependent minima, maxima and
// sums, about a tenth of the plain teapot's time with the scan (docs/benchmarks-log.md, "A
// visit's measures in lanes, and loads that waited for stores").
//
// Every answer is the one-point-at-a-time loop's of renderer/subdivision.cpp bit for bit: each
// lane does a point's operations in the same order, the polygon's lengths are summed in the same
// order, and a range is what std::min and std::max make of the points in turn from the first (a
// point that is not a number is passed over unless it is the first), but for the sign of a zero
// bound, which is always +0 here and which no use of a range can tell.
// tests/renderer/piece_shape_test.cpp compares both widths with that loop.
//
// Compiled twice from renderer/piece_shape.cpp, as renderer/net_projection.cpp is: two lanes for
// any x86-64, four with AVX2 (and no FMA). Only plain data crosses this interface.
#pragma once

namespace fb76 {

// `net`: the 16 points' X, Y, E, W in turn (64 doubles).
struct NetRanges {
  double e_min, e_max, w_min, w_max;
};

// `screen`: the 16 points' (x, y) in turn (32 doubles), point 4i + j at (s, t) = (i/3, j/3).
struct ScanShape {
  double flatness;     // the farthest a point lies from the corners' bilinear map, per coordinate
  bool folds_nowhere;  // every edge along u within 45 degrees of the mean u direction, and so for v
};
struct PolygonLengths {
  double u, v;  // the sums of the rows' segments' |dx| + |dy| along each axis
};

// With the widest build the processor can run.
NetRanges net_ranges(const double* net);
ScanShape scan_shape(const double* screen);
PolygonLengths polygon_lengths(const double* screen);

// Each build by itself, for the tests (the four lanes only where avx2_lanes_available(),
// renderer/lane_builds.hpp).
NetRanges net_ranges_2(const double* net);
NetRanges net_ranges_4(const double* net);
ScanShape scan_shape_2(const double* screen);
ScanShape scan_shape_4(const double* screen);
PolygonLengths polygon_lengths_2(const double* screen);
PolygonLengths polygon_lengths_4(const double* screen);

}  // namespace fb76
