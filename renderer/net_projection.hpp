// A piece's 16 control points projected to the screen, (X/W, Y/W) each, and their box: the
// first thing a visit of the subdivision does (renderer/subdivision.cpp), 16 divisions in pairs.
// In SIMD lanes: one point a vector of two, or two points a vector of four with AVX2, which on
// this project's machine (an AMD EPYC) divides a vector of four in the time of one of two (not
// so on every processor: docs/benchmarks-log.md, "The small footprints' terms kept, a row in
// one loop, a visit's projections in lanes"). Each quotient is the IEEE one, so the screen
// points are the scalar ones bit for bit. The box is what std::min and std::max make of the
// points in turn, a zero bound taken as +0: which zero they keep depends on the order, and no
// comparison tells them apart, so both widths give the box bit for bit.
//
// Compiled twice from renderer/net_projection.cpp, as renderer/newton_lanes.cpp is at its first two
// widths (see there): two lanes for any x86-64, four with AVX2 (and no FMA). Only plain data
// crosses this interface.
#pragma once

namespace fb76 {

struct NetBox {
  double x_min, x_max, y_min, y_max;
};

// `net`: the 16 points' X, Y, Z, W in turn (64 doubles); `screen`: their (x, y) in turn (32).
// With the widest build the processor can run.
NetBox project_net(const double* net, double* screen);

// Each build by itself, for the tests (the four lanes only where avx2_lanes_available(),
// renderer/lane_builds.hpp).
NetBox project_net_2(const double* net, double* screen);
NetBox project_net_4(const double* net, double* screen);

}  // namespace fb76
