// Newton's method at pixel centres, several at once in SIMD lanes (renderer/subdivision.cpp): the
// centres of a piece the direct scan solves, on its power-basis net; and the leaves' starts of
// the subdivision to pixels, each lane on its own leaf's Bernstein net. Each lane takes exactly
// the steps, tests and counts that its centre alone would (the same IEEE operations one by one),
// so every answer and every count is the same; only the chains of dependent operations of
// several centres overlap instead of running one after the other.
//
// The lanes are compiled three times from renderer/newton_lanes.cpp: two to a vector for any
// x86-64 (SSE2), and on x86-64 four to a vector with AVX2 and eight with AVX-512; the widest the
// processor has is chosen when first used. No build enables fused multiply-adds, which would
// round differently. What crosses this interface is plain data (C arrays, no library types), and
// the kernel calls no function of a header but its own lanes' and <immintrin.h>'s intrinsics
// (always inlined, never emitted as functions); the lanes live in a namespace of each width:
// nothing compiled for AVX2 or AVX-512 can be picked by the linker for the baseline code.
#pragma once

#include <cstdint>

#include "renderer/world_map.hpp"

namespace fb76 {

// Centres (starts) handed over at once, solved as groups of a vector each whose chains of
// dependent operations overlap: four groups at eight lanes. 8 until 2026-12-24, when the eight
// lanes made a batch one group: 32 was 0.94 to 0.97 of that time on one thread, though a scanned
// centre whose neighbour above is in its own batch starts cold (docs/benchmarks-log.md, "Newton
// in eight lanes, 32 centres a batch").
inline constexpr int kNewtonBatch = 32;
// Where a Newton step may land and go on: within kStepNearPiece of the piece's parameter square
// (beyond it the centre is another piece's), and, where the piece cannot fold, within kStepInPiece.
inline constexpr double kStepNearPiece = 3;
inline constexpr double kStepInPiece = 0.5;

struct NewtonLanesIn {
  // The piece's net in the power basis of its square: a[4i + j] = (X, Y, E, W) of s^i t^j.
  double a[16][4];
  bool world = false;  // whether `map` is given
  WorldMapIn map;
  double converged;  // Newton's goal on screen, in pixels
  int max_steps;
  int n;  // centres, at most kNewtonBatch
  double cx[kNewtonBatch], cy[kNewtonBatch], s[kNewtonBatch], t[kNewtonBatch];  // the centres; the starts
};

// Leaves of the subdivision to pixels (cover_centres), a centre and a start a lane, each lane
// with the net of its own leaf, evaluated by the Bernstein sums as BernsteinNet evaluates it.
struct NewtonLeavesIn {
  double p[16][4][kNewtonBatch];  // control point 4i + j of each lane's net: X, Y, E, W
  double converged;
  int max_steps;
  int n;
  double cx[kNewtonBatch], cy[kNewtonBatch], s[kNewtonBatch], t[kNewtonBatch];
  bool folds[kNewtonBatch];  // the leaf's image may fold: no second square test
};

enum class LaneEnd : std::uint8_t { failed, outside, stopped };

struct NewtonLanesOut {
  // Per centre: how its Newton ended; where it last evaluated the net (s, t), the residual
  // there and the last step's screen derivatives (ds, dt, which the edge margins use).
  LaneEnd end[kNewtonBatch];
  double s[kNewtonBatch], t[kNewtonBatch], residual[kNewtonBatch];
  double ds_x[kNewtonBatch], ds_y[kNewtonBatch], dt_x[kNewtonBatch], dt_y[kNewtonBatch];
  // Of a scanned piece's centres (NewtonLanesIn) only: the screen derivatives at the last point
  // itself, the pixel's own for its footprint.
  double at_ds_x[kNewtonBatch], at_ds_y[kNewtonBatch], at_dt_x[kNewtonBatch], at_dt_y[kNewtonBatch];
  // ... and the step in (s, t) that the last step's derivatives make for a pixel down on screen
  // (0, 0 where no step was derived): a start for the centre below.
  double down_s[kNewtonBatch], down_t[kNewtonBatch];
  // ... and the eye depth (E) where each stopped (0 for the leaves).
  double depth[kNewtonBatch];
  // ... and, where the world map is given, the world's point and unit normal there, mapped back
  // from the net's X, Y and E (its homogeneous point) and their derivatives along s and t, which
  // the shading takes rather than evaluating the patch again; and how far the frame went (a
  // FrameEnd: 1 a short tangent, 2 degenerate, 3 given; only where given are the point and
  // normal numbers to read).
  double px[kNewtonBatch], py[kNewtonBatch], pz[kNewtonBatch];
  double nx[kNewtonBatch], ny[kNewtonBatch], nz[kNewtonBatch];
  std::int64_t frame_end[kNewtonBatch];
  // Of all the centres, as solve_centre counts them: points evaluated, residuals taken, steps
  // derived, updates made, second square tests.
  std::uint64_t points, residuals, derivations, updates, near_tests;
};

// The build the processor can run (the widest), chosen once.
void newton_in_lanes(const NewtonLanesIn& in, NewtonLanesOut& out);
void newton_in_lanes(const NewtonLeavesIn& in, NewtonLanesOut& out);

// Each build by itself, for the tests: two lanes (any x86-64), four (AVX2; only where
// avx2_lanes_available(), renderer/lane_builds.hpp), eight (AVX-512; only where
// avx512_lanes_available()).
void newton_in_lanes_2(const NewtonLanesIn& in, NewtonLanesOut& out);
void newton_in_lanes_2(const NewtonLeavesIn& in, NewtonLanesOut& out);
void newton_in_lanes_4(const NewtonLanesIn& in, NewtonLanesOut& out);
void newton_in_lanes_4(const NewtonLeavesIn& in, NewtonLanesOut& out);
void newton_in_lanes_8(const NewtonLanesIn& in, NewtonLanesOut& out);
void newton_in_lanes_8(const NewtonLeavesIn& in, NewtonLanesOut& out);

}  // namespace fb76
