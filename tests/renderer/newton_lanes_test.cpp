// The direct scan's Newton lanes (renderer/newton_lanes.hpp): every lane ends where its centre
// alone ends, with the same counts, at either width; and where a lane says it stopped, the net's
// point there is the centre to Newton's goal (evaluated here apart, in plain double).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "renderer/newton_lanes.hpp"

namespace fb76 {
namespace {

constexpr double kGoal = 1e-9;

// A piece some 6 pixels across near (200, 100), nearly bilinear, under a perspective whose W
// (= E) changes by a few per cent across it: its net in the power basis of its square.
NewtonLanesIn piece(std::mt19937& rng) {
  std::uniform_real_distribution<double> small(-0.3, 0.3);
  NewtonLanesIn in{};
  const double w0 = 20, dw_s = 0.4 + small(rng), dw_t = small(rng);
  // (X, Y) = W (x, y): the screen point times W, so that X / W is the picture's x.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = (i == 0 && j == 0 ? 200 : i == 1 && j == 0 ? 6 : i == 0 && j == 1 ? 1 : i + j <= 3 ? small(rng) : 0);
      const double y = (i == 0 && j == 0 ? 100 : i == 0 && j == 1 ? 6 : i == 1 && j == 0 ? -1 : i + j <= 3 ? small(rng) : 0);
      const double w = i == 0 && j == 0 ? w0 : i == 1 && j == 0 ? dw_s : i == 0 && j == 1 ? dw_t : 0;
      in.a[4 * i + j][0] = x * w0, in.a[4 * i + j][1] = y * w0;
      in.a[4 * i + j][2] = in.a[4 * i + j][3] = w;
    }
  in.converged = kGoal;
  in.max_steps = 40;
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

void expect_same_lane(const NewtonLanesOut& a, int i, const NewtonLanesOut& b, int j) {
  EXPECT_EQ(a.end[i], b.end[j]);
  for (const auto field : {&NewtonLanesOut::s, &NewtonLanesOut::t, &NewtonLanesOut::residual, &NewtonLanesOut::ds_x,
                           &NewtonLanesOut::ds_y, &NewtonLanesOut::dt_x, &NewtonLanesOut::dt_y})
    EXPECT_EQ(std::memcmp(&(a.*field)[i], &(b.*field)[j], sizeof(double)), 0) << "bit for bit";
  EXPECT_EQ(a.derived[i], b.derived[j]);
}

std::uint64_t tally(const NewtonLanesOut& o) { return o.points + o.residuals + o.derivations + o.updates + o.near_tests; }

// The net's screen point at (s, t), summed directly over the power basis.
void screen_point(const NewtonLanesIn& in, double s, double t, double& x, double& y) {
  double q[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 4; ++c) q[c] += in.a[4 * i + j][c] * std::pow(s, i) * std::pow(t, j);
  x = q[0] / q[3], y = q[1] / q[3];
}

void check_width(void (*solve)(const NewtonLanesIn&, NewtonLanesOut&)) {
  std::mt19937 rng(1976);
  int ends[3] = {0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    NewtonLanesIn in = piece(rng);
    centres(rng, in, 1 + trial % kNewtonBatch);
    NewtonLanesOut together{};
    solve(in, together);
    std::uint64_t alone_tally = 0, alone_points = 0;
    for (int k = 0; k < in.n; ++k) {
      NewtonLanesIn one = in;
      one.n = 1, one.cx[0] = in.cx[k], one.cy[0] = in.cy[k], one.s[0] = in.s[k], one.t[0] = in.t[k];
      NewtonLanesOut alone{};
      solve(one, alone);
      expect_same_lane(together, k, alone, 0);
      alone_tally += tally(alone), alone_points += alone.points;
      ++ends[static_cast<int>(together.end[k])];
      if (together.end[k] == LaneEnd::stopped && together.residual[k] < kGoal) {
        double x, y;
        screen_point(in, together.s[k], together.t[k], x, y);
        EXPECT_NEAR(x, in.cx[k], 1e-8);
        EXPECT_NEAR(y, in.cy[k], 1e-8);
      }
    }
    EXPECT_EQ(together.points, alone_points);
    EXPECT_EQ(tally(together), alone_tally);
  }
  // Every way of ending was met: the centres inside the piece, those beyond it and the starts
  // that fail.
  EXPECT_GT(ends[static_cast<int>(LaneEnd::stopped)], 1000);
  EXPECT_GT(ends[static_cast<int>(LaneEnd::outside)], 100);
}

TEST(NewtonLanes, EachLaneEndsAsItsCentreAloneOnTwoLanes) { check_width(newton_in_lanes_2); }

TEST(NewtonLanes, EachLaneEndsAsItsCentreAloneOnFourLanes) {
  if (!newton_lanes_avx2_available()) GTEST_SKIP() << "no AVX2 here";
  check_width(newton_in_lanes_4);
}

TEST(NewtonLanes, TheWidthsGiveTheSameNumbers) {
  if (!newton_lanes_avx2_available()) GTEST_SKIP() << "no AVX2 here";
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 2000; ++trial) {
    NewtonLanesIn in = piece(rng);
    centres(rng, in, 1 + trial % kNewtonBatch);
    NewtonLanesOut two{}, four{};
    newton_in_lanes_2(in, two);
    newton_in_lanes_4(in, four);
    for (int k = 0; k < in.n; ++k) expect_same_lane(two, k, four, k);
    EXPECT_EQ(tally(two), tally(four));
  }
}

// A start where W is not positive fails at once, as solve_centre's does, and is counted once.
TEST(NewtonLanes, AStartBehindTheEyeFails) {
  std::mt19937 rng(7);
  NewtonLanesIn in = piece(rng);
  centres(rng, in, 2);
  in.s[1] = -1000;  // W = 20 + 0.4 s goes through zero well before
  NewtonLanesOut out{};
  newton_in_lanes(in, out);
  EXPECT_EQ(out.end[1], LaneEnd::failed);
  EXPECT_NE(out.end[0], LaneEnd::failed);
}

}  // namespace
}  // namespace fb76
