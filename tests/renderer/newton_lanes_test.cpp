// Newton's lanes (renderer/newton_lanes.hpp), on a scanned piece's power-basis net and on
// leaves' Bernstein nets: every lane ends where its centre alone ends, with the same counts, at
// every width; and where a lane says it stopped, the net's point there is the centre to Newton's
// goal (evaluated here apart, in plain double), and a scanned piece's lane's frame in the world
// is WorldFrames::at's on the net there, given or refused alike.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include "renderer/lane_builds.hpp"
#include "renderer/newton_lanes.hpp"
#include "renderer/world_frame.hpp"

namespace fb76 {
namespace {

constexpr double kGoal = 1e-9;

// How the stopped lanes' frames in the world ended, by FrameEnd, over a test.
std::array<int, 4>& frame_ends() {
  static std::array<int, 4> ends{};
  return ends;
}

// A piece some 6 pixels across near (200, 100), nearly bilinear, under a perspective whose W
// changes by a few per cent across it, with an eye depth E of its own: its net in the power
// basis of its square.
NewtonLanesIn piece(std::mt19937& rng) {
  std::uniform_real_distribution<double> small(-0.3, 0.3);
  NewtonLanesIn in{};
  const double w0 = 20, dw_s = 0.4 + small(rng), dw_t = small(rng);
  // (X, Y) = W0 (x, y) for a polynomial (x, y) about (200, 100), so that X / W is near x, y
  // where W is near W0.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = (i == 0 && j == 0 ? 200 : i == 1 && j == 0 ? 6 : i == 0 && j == 1 ? 1 : i + j <= 3 ? small(rng) : 0);
      const double y = (i == 0 && j == 0 ? 100 : i == 0 && j == 1 ? 6 : i == 1 && j == 0 ? -1 : i + j <= 3 ? small(rng) : 0);
      const double w = i == 0 && j == 0 ? w0 : i == 1 && j == 0 ? dw_s : i == 0 && j == 1 ? dw_t : 0;
      // E is W's in perspective; here another polynomial (as in an orthographic view, where W
      // is 1), so that a lane that sums W for E is seen.
      const double e = i == 0 && j == 0 ? 1.5 * w0 : i == 1 && j == 0 ? -dw_t : i == 0 && j == 1 ? dw_s
                       : i + j <= 3 ? 0.1 * small(rng) : 0;
      in.a[4 * i + j][0] = x * w0, in.a[4 * i + j][1] = y * w0;
      in.a[4 * i + j][2] = e, in.a[4 * i + j][3] = w;
    }
  in.converged = kGoal;
  in.max_steps = 40;
  // A map back to a world, some invertible 3 x 3 and an offset; its tests' bounds WorldFrames',
  // or raised so that every tangent is refused as short, or every normal as degenerate.
  std::uniform_real_distribution<double> entry(-1, 1);
  in.world = true;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) in.map.m[c][r] = (c == r ? 2 : 0) + entry(rng);
  for (int r = 0; r < 3; ++r) in.map.offset[r] = (r == 2 ? 10 : 1) * entry(rng);
  in.map.tangent_floor = WorldFrames::kTangentFloor, in.map.degenerate = WorldFrames::kDegenerate;
  const auto bounds = rng() % 3;
  if (bounds == 1) in.map.tangent_floor = 1;
  if (bounds == 2) in.map.degenerate = 1e3;
  return in;
}

// Centres over the piece's box and a little beyond, with starts near and far from the answer.
void centres(std::mt19937& rng, NewtonLanesIn& in, int n) {
  std::uniform_real_distribution<double> x(198, 210), y(98, 109), st(-0.2, 1.2), wild(-50, 50);
  in.n = n;
  for (int k = 0; k < n; ++k) {
    in.cx[k] = std::floor(x(rng)) + 0.5, in.cy[k] = std::floor(y(rng)) + 0.5;
    const bool far = rng() % 8 == 0;  // some start where Newton leaves the square at once
    in.s[k] = far ? wild(rng) : st(rng), in.t[k] = far ? wild(rng) : st(rng);
  }
}

// Leaves about a pixel across near (300, 200), each lane its own, in the Bernstein form of their
// square; every third one may fold (no second square test).
NewtonLeavesIn leaves(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> small(-0.08, 0.08), cell(0, 4), start(-0.2, 1.2);
  NewtonLeavesIn in{};
  in.converged = kGoal, in.max_steps = 40, in.n = n;
  for (int e = 0; e < n; ++e) {
    const double x0 = 300 + std::floor(cell(rng)), y0 = 200 + std::floor(cell(rng)), w = 10 + cell(rng);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double x = x0 + 1.2 * i / 3 + small(rng), y = y0 + 1.1 * j / 3 + 0.2 * i / 3 + small(rng);
        const double wk = w * (1 + 0.01 * i);
        in.p[4 * i + j][0][e] = x * wk, in.p[4 * i + j][1][e] = y * wk;
        in.p[4 * i + j][2][e] = in.p[4 * i + j][3][e] = wk;
      }
    in.cx[e] = x0 + 0.5 + std::floor(cell(rng) / 2) - 1, in.cy[e] = y0 + 0.5 + std::floor(cell(rng) / 2) - 1;
    in.s[e] = start(rng), in.t[e] = start(rng);
    in.folds[e] = rng() % 3 == 0;
  }
  return in;
}

NewtonLeavesIn alone(const NewtonLeavesIn& in, int k) {
  NewtonLeavesIn one = in;
  one.n = 1;
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 4; ++c) one.p[i][c][0] = in.p[i][c][k];
  one.cx[0] = in.cx[k], one.cy[0] = in.cy[k], one.s[0] = in.s[k], one.t[0] = in.t[k], one.folds[0] = in.folds[k];
  return one;
}

NewtonLanesIn alone(const NewtonLanesIn& in, int k) {
  NewtonLanesIn one = in;
  one.n = 1, one.cx[0] = in.cx[k], one.cy[0] = in.cy[k], one.s[0] = in.s[k], one.t[0] = in.t[k];
  return one;
}

// The frame on screen is a scanned piece's only.
template <class In>
void expect_same_lane(const NewtonLanesOut& a, int i, const NewtonLanesOut& b, int j) {
  EXPECT_EQ(a.end[i], b.end[j]);
  std::vector<double (NewtonLanesOut::*)[kNewtonBatch]> fields = {
      &NewtonLanesOut::s,       &NewtonLanesOut::t,       &NewtonLanesOut::residual, &NewtonLanesOut::ds_x,
      &NewtonLanesOut::ds_y,    &NewtonLanesOut::dt_x,    &NewtonLanesOut::dt_y,     &NewtonLanesOut::at_ds_x,
      &NewtonLanesOut::at_ds_y, &NewtonLanesOut::at_dt_x, &NewtonLanesOut::at_dt_y,  &NewtonLanesOut::down_s,
      &NewtonLanesOut::down_t,  &NewtonLanesOut::depth};
  if (std::is_same_v<In, NewtonLanesIn>) {
    EXPECT_EQ(a.frame_end[i], b.frame_end[j]);
    if (a.frame_end[i] == static_cast<std::int64_t>(FrameEnd::given))
      fields.insert(fields.end(), {&NewtonLanesOut::px, &NewtonLanesOut::py, &NewtonLanesOut::pz, &NewtonLanesOut::nx,
                                   &NewtonLanesOut::ny, &NewtonLanesOut::nz});
  }
  for (const auto field : fields) EXPECT_EQ(std::memcmp(&(a.*field)[i], &(b.*field)[j], sizeof(double)), 0) << "bit for bit";
}

std::uint64_t tally(const NewtonLanesOut& o) { return o.points + o.residuals + o.derivations + o.updates + o.near_tests; }

// Lane k's screen point at (s, t), summed directly over the Bernstein basis.
void screen_point(const NewtonLeavesIn& in, int k, double s, double t, double& x, double& y) {
  const auto b = [](int i, double u) { return (i == 0 || i == 3 ? 1 : 3) * std::pow(u, i) * std::pow(1 - u, 3 - i); };
  double q[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 4; ++c) q[c] += in.p[4 * i + j][c][k] * b(i, s) * b(j, t);
  x = q[0] / q[3], y = q[1] / q[3];
}

// The net's screen point at (s, t), summed directly over the power basis.
void screen_point(const NewtonLanesIn& in, int, double s, double t, double& x, double& y) {
  double q[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 4; ++c) q[c] += in.a[4 * i + j][c] * std::pow(s, i) * std::pow(t, j);
  x = q[0] / q[3], y = q[1] / q[3];
}

// A scanned piece's lane: the screen derivatives it gives at its last point are those of the
// net there, by central differences of the direct sums (a step of 1e-5 of the square: errors
// about 1e-10 against derivatives of a few pixels); leaves give none.
void expect_footprint_derivatives(const NewtonLanesIn& in, const NewtonLanesOut& o, int k) {
  constexpr double h = 1e-5;
  double x0, y0, x1, y1;
  screen_point(in, k, o.s[k] - h, o.t[k], x0, y0);
  screen_point(in, k, o.s[k] + h, o.t[k], x1, y1);
  EXPECT_NEAR(o.at_ds_x[k], (x1 - x0) / (2 * h), 1e-6);
  EXPECT_NEAR(o.at_ds_y[k], (y1 - y0) / (2 * h), 1e-6);
  screen_point(in, k, o.s[k], o.t[k] - h, x0, y0);
  screen_point(in, k, o.s[k], o.t[k] + h, x1, y1);
  EXPECT_NEAR(o.at_dt_x[k], (x1 - x0) / (2 * h), 1e-6);
  EXPECT_NEAR(o.at_dt_y[k], (y1 - y0) / (2 * h), 1e-6);
  // The eye depth there is the net's E.
  double q = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q += in.a[4 * i + j][2] * std::pow(o.s[k], i) * std::pow(o.t[k], j);
  EXPECT_NEAR(o.depth[k], q, 1e-12 * (1 + std::abs(q)));
  // Its frame in the world: WorldFrames::at's on the net's homogeneous point and tangents there,
  // summed here directly (the slopes by the power rule), to rounding: the sums' order differs,
  // over an X of some 4000.
  const auto sum = [&in](int c, double s, double t, int ds, int dt) {
    const auto term = [](int i, int d, double x) { return d == 0 ? std::pow(x, i) : i == 0 ? 0.0 : i * std::pow(x, i - 1); };
    double v = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) v += in.a[4 * i + j][c] * term(i, ds, s) * term(j, dt, t);
    return v;
  };
  const double s = o.s[k], t = o.t[k];
  const ScreenFrame on_screen{glm::dvec3(sum(0, s, t, 0, 0), sum(1, s, t, 0, 0), sum(2, s, t, 0, 0)),
                              glm::dvec3(sum(0, s, t, 1, 0), sum(1, s, t, 1, 0), sum(2, s, t, 1, 0)),
                              glm::dvec3(sum(0, s, t, 0, 1), sum(1, s, t, 0, 1), sum(2, s, t, 0, 1))};
  BezierPatch::Frame want{};
  const FrameEnd end = WorldFrames(in.map).at(on_screen, want);
  ++frame_ends()[static_cast<int>(end)];
  EXPECT_EQ(o.frame_end[k], static_cast<std::int64_t>(end));
  if (end == FrameEnd::given) {
    const glm::dvec3 position(o.px[k], o.py[k], o.pz[k]), normal(o.nx[k], o.ny[k], o.nz[k]);
    EXPECT_LT(glm::length(position - want.position), 1e-12 * (1 + glm::length(want.position)));
    EXPECT_LT(glm::length(normal - want.normal), 1e-12);
  }
  // The start it gives the centre below: the last step's derivatives take it a pixel down.
  if (o.derivations > 0 && (o.down_s[k] != 0 || o.down_t[k] != 0)) {
    EXPECT_NEAR(o.ds_x[k] * o.down_s[k] + o.dt_x[k] * o.down_t[k], 0, 1e-12);
    EXPECT_NEAR(o.ds_y[k] * o.down_s[k] + o.dt_y[k] * o.down_t[k], 1, 1e-12);
  }
}
void expect_footprint_derivatives(const NewtonLeavesIn&, const NewtonLanesOut& o, int k) {
  EXPECT_EQ(o.at_ds_x[k], 0.0);
  EXPECT_EQ(o.at_dt_y[k], 0.0);
  EXPECT_EQ(o.down_s[k], 0.0);
  EXPECT_EQ(o.down_t[k], 0.0);
  EXPECT_EQ(o.depth[k], 0.0);
}

NewtonLanesIn pieces(std::mt19937& rng, int n) {
  NewtonLanesIn in = piece(rng);
  centres(rng, in, n);
  return in;
}

template <class In>
void check_width(void (*solve)(const In&, NewtonLanesOut&), In (*make)(std::mt19937&, int)) {
  std::mt19937 rng(1976);
  int ends[3] = {0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    const In in = make(rng, 1 + trial % kNewtonBatch);
    NewtonLanesOut together{};
    solve(in, together);
    std::uint64_t alone_tally = 0, alone_points = 0;
    for (int k = 0; k < in.n; ++k) {
      NewtonLanesOut one{};
      solve(alone(in, k), one);
      expect_same_lane<In>(together, k, one, 0);
      alone_tally += tally(one), alone_points += one.points;
      ++ends[static_cast<int>(together.end[k])];
      if (together.end[k] == LaneEnd::stopped && together.residual[k] < kGoal) {
        double x, y;
        screen_point(in, k, together.s[k], together.t[k], x, y);
        EXPECT_NEAR(x, in.cx[k], 1e-8);
        EXPECT_NEAR(y, in.cy[k], 1e-8);
        expect_footprint_derivatives(in, together, k);
      }
    }
    EXPECT_EQ(together.points, alone_points);
    EXPECT_EQ(tally(together), alone_tally);
  }
  // The centres inside the piece and those beyond it were both met; and of a piece's stopped
  // lanes, frames given and refused both ways.
  EXPECT_GT(ends[static_cast<int>(LaneEnd::stopped)], 1000);
  EXPECT_GT(ends[static_cast<int>(LaneEnd::outside)], 100);
  if (std::is_same_v<In, NewtonLanesIn>) {
    for (const FrameEnd e : {FrameEnd::short_tangent, FrameEnd::degenerate, FrameEnd::given})
      EXPECT_GT(frame_ends()[static_cast<int>(e)], 300) << static_cast<int>(e);
  }
  frame_ends() = {};
}

using PieceSolve = void (*)(const NewtonLanesIn&, NewtonLanesOut&);
using LeafSolve = void (*)(const NewtonLeavesIn&, NewtonLanesOut&);

template <class In>
void check_widths_agree(In (*make)(std::mt19937&, int), void (*wide)(const In&, NewtonLanesOut&)) {
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 2000; ++trial) {
    const In in = make(rng, 1 + trial % kNewtonBatch);
    NewtonLanesOut two{}, other{};
    newton_in_lanes_2(in, two);
    wide(in, other);
    for (int k = 0; k < in.n; ++k) expect_same_lane<In>(two, k, other, k);
    EXPECT_EQ(tally(two), tally(other));
  }
}

TEST(NewtonLanes, EachLaneEndsAsItsCentreAloneOnTwoLanes) {
  check_width(static_cast<PieceSolve>(newton_in_lanes_2), pieces);
  check_width(static_cast<LeafSolve>(newton_in_lanes_2), leaves);
}

TEST(NewtonLanes, EachLaneEndsAsItsCentreAloneOnFourLanes) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "no AVX2 here";
  check_width(static_cast<PieceSolve>(newton_in_lanes_4), pieces);
  check_width(static_cast<LeafSolve>(newton_in_lanes_4), leaves);
}

TEST(NewtonLanes, EachLaneEndsAsItsCentreAloneOnEightLanes) {
  if (!avx512_lanes_available()) GTEST_SKIP() << "no AVX-512 here";
  check_width(static_cast<PieceSolve>(newton_in_lanes_8), pieces);
  check_width(static_cast<LeafSolve>(newton_in_lanes_8), leaves);
}

TEST(NewtonLanes, TheWidthsGiveTheSameNumbers) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "no AVX2 here";
  check_widths_agree(pieces, static_cast<PieceSolve>(newton_in_lanes_4));
  check_widths_agree(leaves, static_cast<LeafSolve>(newton_in_lanes_4));
}

TEST(NewtonLanes, EightLanesGiveTheNumbersOfTwo) {
  if (!avx512_lanes_available()) GTEST_SKIP() << "no AVX-512 here";
  check_widths_agree(pieces, static_cast<PieceSolve>(newton_in_lanes_8));
  check_widths_agree(leaves, static_cast<LeafSolve>(newton_in_lanes_8));
}

// A leaf that may fold takes no second square test: a step landing between half a square and
// three squares beyond goes on where, on a leaf that cannot fold, it ends outside.
TEST(NewtonLanes, AFoldingLeafGoesOnWhereAFlatOneStops) {
  std::mt19937 rng(11);
  int differ = 0;
  for (int trial = 0; trial < 500; ++trial) {
    NewtonLeavesIn in = leaves(rng, 1);
    in.s[0] = 2.0, in.t[0] = 0.5;  // a start far out: its first step lands well beyond half a square
    in.folds[0] = false;
    NewtonLanesOut flat{}, folding{};
    newton_in_lanes(in, flat);
    in.folds[0] = true;
    newton_in_lanes(in, folding);
    EXPECT_LE(folding.near_tests, 0u);
    differ += flat.end[0] != folding.end[0] || flat.points != folding.points;
  }
  EXPECT_GT(differ, 0);
}

// A start where W is not positive fails at once, as solve_centre's does, and is counted once.
TEST(NewtonLanes, AStartBehindTheEyeFails) {
  std::mt19937 rng(7);
  NewtonLanesIn in = pieces(rng, 2);
  in.s[1] = -1000;  // W = 20 + 0.4 s goes through zero well before
  NewtonLanesOut out{};
  newton_in_lanes(in, out);
  EXPECT_EQ(out.end[1], LaneEnd::failed);
  EXPECT_NE(out.end[0], LaneEnd::failed);
}

}  // namespace
}  // namespace fb76
