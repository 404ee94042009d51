// A visit's measures of a piece in lanes (renderer/piece_shape.hpp): at both widths each is the
// loop's of one point at a time bit for bit (the loops below are those renderer/subdivision.cpp
// keeps for the other arithmetics, written here in double), on random nets from nearly affine to
// folded, and on the cases that a reduction in another order would get wrong: points that are
// not numbers, first or later, zeros of both signs, infinities, exact ties of the polygon's
// lengths, each of the 24 edges of the fold test failing alone, and edges exactly at its bound.
#include "renderer/piece_shape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "renderer/lane_builds.hpp"

namespace fb76 {
namespace {

// --- The loops of one point at a time. ---

NetRanges ranges_one_by_one(const double (&net)[64]) {
  NetRanges r{net[2], net[2], net[3], net[3]};
  for (int k = 0; k < 16; ++k) {
    r.e_min = std::min(r.e_min, net[4 * k + 2]), r.e_max = std::max(r.e_max, net[4 * k + 2]);
    r.w_min = std::min(r.w_min, net[4 * k + 3]), r.w_max = std::max(r.w_max, net[4 * k + 3]);
  }
  return r;
}

struct P {
  double x, y;
};
P at(const double (&s)[32], int k) { return {s[2 * k], s[2 * k + 1]}; }
P minus(P a, P b) { return {a.x - b.x, a.y - b.y}; }
double cross(P a, P b) { return a.x * b.y - a.y * b.x; }

double flatness_one_by_one(const double (&s)[32]) {
  double flatness = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double a = double(i) / 3, b = double(j) / 3;
      const auto bilinear = [&](int c) {
        return (1 - a) * ((1 - b) * s[0 + c] + b * s[6 + c]) + a * ((1 - b) * s[24 + c] + b * s[30 + c]);
      };
      const double dx = s[2 * (4 * i + j)] - bilinear(0), dy = s[2 * (4 * i + j) + 1] - bilinear(1);
      flatness = std::max(flatness, std::max(std::abs(dx), std::abs(dy)));
    }
  return flatness;
}

bool folds_nowhere_one_by_one(const double (&s)[32]) {
  const P u = minus(P{at(s, 12).x - at(s, 0).x + at(s, 15).x, at(s, 12).y - at(s, 0).y + at(s, 15).y}, at(s, 3));
  const P v = minus(P{at(s, 3).x - at(s, 0).x + at(s, 15).x, at(s, 3).y - at(s, 0).y + at(s, 15).y}, at(s, 12));
  const double det = cross(u, v);
  if (!(std::abs(det) > 0)) return false;
  const double sign = det > 0 ? 1 : -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const P du = minus(at(s, 4 * (i + 1) + j), at(s, 4 * i + j)), dv = minus(at(s, 4 * j + i + 1), at(s, 4 * j + i));
      if (!(sign * cross(du, v) > std::abs(cross(u, du)))) return false;
      if (!(sign * cross(u, dv) > std::abs(cross(dv, v)))) return false;
    }
  return true;
}

PolygonLengths lengths_one_by_one(const double (&s)[32]) {
  PolygonLengths l{0, 0};
  for (int k = 0; k < 4; ++k)
    for (int m = 0; m < 3; ++m) {
      const P du = minus(at(s, k + 4 * (m + 1)), at(s, k + 4 * m)), dv = minus(at(s, 4 * k + m + 1), at(s, 4 * k + m));
      l.u += std::abs(du.x) + std::abs(du.y);
      l.v += std::abs(dv.x) + std::abs(dv.y);
    }
  return l;
}

// --- The comparisons. ---

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
// A range's bound: the same number, a zero of either sign as +0 (the lanes' is always +0), or
// both not numbers.
bool same_bound(double lanes, double loop) {
  if (std::isnan(loop)) return std::isnan(lanes);
  return same_bits(lanes, loop + 0.0);
}

struct Builds {
  NetRanges (*ranges)(const double*);
  ScanShape (*shape)(const double*);
  PolygonLengths (*lengths)(const double*);
};
std::vector<Builds> builds() {
  std::vector<Builds> b{{net_ranges_2, scan_shape_2, polygon_lengths_2}, {net_ranges, scan_shape, polygon_lengths}};
  if (avx2_lanes_available()) b.push_back({net_ranges_4, scan_shape_4, polygon_lengths_4});
  return b;
}

void expect_ranges_as_one_by_one(const double (&net)[64]) {
  const NetRanges expected = ranges_one_by_one(net);
  for (const Builds& b : builds()) {
    const NetRanges got = b.ranges(net);
    EXPECT_TRUE(same_bound(got.e_min, expected.e_min)) << got.e_min << " " << expected.e_min;
    EXPECT_TRUE(same_bound(got.e_max, expected.e_max)) << got.e_max << " " << expected.e_max;
    EXPECT_TRUE(same_bound(got.w_min, expected.w_min)) << got.w_min << " " << expected.w_min;
    EXPECT_TRUE(same_bound(got.w_max, expected.w_max)) << got.w_max << " " << expected.w_max;
  }
}

// What the screen points make, at every width; the fold test's answer is returned.
bool expect_screen_as_one_by_one(const double (&s)[32]) {
  const double flatness = flatness_one_by_one(s);
  const bool folds_nowhere = folds_nowhere_one_by_one(s);
  const PolygonLengths lengths = lengths_one_by_one(s);
  for (const Builds& b : builds()) {
    const ScanShape shape = b.shape(s);
    EXPECT_TRUE(same_bits(shape.flatness, flatness)) << shape.flatness << " " << flatness;
    EXPECT_EQ(shape.folds_nowhere, folds_nowhere);
    const PolygonLengths l = b.lengths(s);
    EXPECT_TRUE(same_bits(l.u, lengths.u)) << l.u << " " << lengths.u;
    EXPECT_TRUE(same_bits(l.v, lengths.v)) << l.v << " " << lengths.v;
  }
  return folds_nowhere;
}

// A net's screen points: an affine grid (s, t) -> origin + s a + t b, each point moved by up to
// `noise` pixels each way.
void grid(double (&s)[32], std::mt19937& rng, double noise) {
  std::uniform_real_distribution<double> coordinate(-600, 600), side(-40, 40), jitter(-1, 1);
  const double ox = coordinate(rng), oy = coordinate(rng), ax = side(rng), ay = side(rng), bx = side(rng),
               by = side(rng);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      s[2 * (4 * i + j)] = ox + i * ax + j * bx + noise * jitter(rng);
      s[2 * (4 * i + j) + 1] = oy + i * ay + j * by + noise * jitter(rng);
    }
}

TEST(PieceShape, RangesAreTheLoopsOnRandomNets) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> coordinate(-3000, 3000), weight(-2, 40);
  for (int k = 0; k < 5000; ++k) {
    double net[64];
    for (double& c : net) c = coordinate(rng);
    for (int q = 0; q < 16; ++q) net[4 * q + 3] = weight(rng);
    expect_ranges_as_one_by_one(net);
  }
}

// From nearly affine to folded: both answers of the fold test come up many times.
TEST(PieceShape, ScreenMeasuresAreTheLoopsOnRandomNets) {
  std::mt19937 rng(43);
  int none = 0, some = 0;
  for (const double noise : {0.0, 1e-9, 0.01, 0.3, 3.0, 30.0})
    for (int k = 0; k < 2000; ++k) {
      double s[32];
      grid(s, rng, noise);
      (expect_screen_as_one_by_one(s) ? none : some) += 1;
    }
  EXPECT_GT(none, 2000);
  EXPECT_GT(some, 2000);
}

// A range is the first point's when that is not a number, and passes over any later one that
// is not; at any point, on any lane of either width.
TEST(PieceShape, PointsThatAreNotNumbersAreRangedAsTheLoopRangesThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int odd = 0; odd < 16; ++odd) {
    double net[64];
    for (int q = 0; q < 16; ++q) net[4 * q] = q, net[4 * q + 1] = -q, net[4 * q + 2] = 10 - q, net[4 * q + 3] = q % 5 + 1;
    net[4 * odd + 2] = nan, net[4 * odd + 3] = nan;
    expect_ranges_as_one_by_one(net);
    const NetRanges r = net_ranges(net);
    EXPECT_EQ(std::isnan(r.w_min), odd == 0);
    if (odd != 0) {
      EXPECT_EQ(r.e_min, odd == 15 ? -4 : -5);
    }
  }
}

TEST(PieceShape, ZerosAndInfinitiesAreRangedAsTheLoopRangesThem) {
  const double inf = std::numeric_limits<double>::infinity();
  for (int first = 0; first < 16; ++first) {
    double net[64];
    for (int q = 0; q < 16; ++q) net[4 * q] = 1, net[4 * q + 1] = 1, net[4 * q + 2] = 1, net[4 * q + 3] = 1;
    net[4 * first + 2] = -0.0, net[4 * ((first + 5) % 16) + 2] = 0.0;
    net[4 * first + 3] = inf, net[4 * ((first + 7) % 16) + 3] = -inf;
    expect_ranges_as_one_by_one(net);
    const NetRanges r = net_ranges(net);
    EXPECT_TRUE(same_bits(r.e_min, 0.0));
    EXPECT_EQ(r.w_max, inf);
    EXPECT_EQ(r.w_min, -inf);
  }
}

// A point's x or y not a number, or infinite, at each point: the flatness passes over a point
// whose x is not a number (std::max's order), and the fold test fails.
TEST(PieceShape, ScreenPointsThatAreNotFiniteAreMeasuredAsTheLoopMeasuresThem) {
  std::mt19937 rng(47);
  for (const double odd : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 2; ++c) {
        double s[32];
        grid(s, rng, 0.01);
        s[2 * k + c] = odd;
        EXPECT_FALSE(expect_screen_as_one_by_one(s));
      }
}

// Each of the 24 edges of the fold test, bent alone past 45 degrees from its mean direction in a
// piece that otherwise passes: the test fails, on every lane of either width.
TEST(PieceShape, EachEdgeOfTheFoldTestCanFailItAlone) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      for (const bool along_u : {true, false}) {
        double s[32];
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) s[2 * (4 * a + b)] = 10 * a, s[2 * (4 * a + b) + 1] = 10 * b;
        ASSERT_TRUE(expect_screen_as_one_by_one(s));
        // The edge's far end moved across it by twice its length (a corner moves a mean direction
        // too, by a third as much).
        const int far = along_u ? 4 * (i + 1) + j : 4 * j + i + 1;
        s[2 * far + (along_u ? 1 : 0)] += 20;
        EXPECT_FALSE(expect_screen_as_one_by_one(s)) << i << " " << j << " " << along_u;
      }
}

// An edge exactly at 45 degrees from its mean direction, or of no length, fails the fold test
// (which asks for more than 45 degrees' room), on a lane of either half of either width.
TEST(PieceShape, AnEdgeAtTheFoldTestsBoundOrOfNoLengthFailsIt) {
  for (int j = 1; j < 3; ++j)
    for (const bool collapsed : {false, true}) {
      double s[32];
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) s[2 * (4 * a + b)] = 10 * a, s[2 * (4 * a + b) + 1] = 10 * b;
      const int moved = 4 + j;  // point (1, j): the end of the edge along u from (0, j)
      if (collapsed) {
        s[2 * moved] = s[2 * j];  // onto (0, j): that edge has no length
      } else {
        s[2 * moved + 1] += 10;  // that edge (10, 10): a = |b| in the frame of the mean directions
      }
      EXPECT_FALSE(expect_screen_as_one_by_one(s)) << j << " " << collapsed;
    }
}

// A square net's two lengths are the same sums in the same order, a tie, at any size; so is a
// net with its corners gone to one point (whose mean directions have no cross product).
TEST(PieceShape, TiesAndCollapsedNetsAreMeasuredAsTheLoopMeasuresThem) {
  for (const double size : {1e-300, 1e-3, 1.0 / 3, 7.0, 1e300}) {
    double s[32];
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) s[2 * (4 * a + b)] = size * a / 3, s[2 * (4 * a + b) + 1] = size * b / 3;
    expect_screen_as_one_by_one(s);
    const PolygonLengths l = polygon_lengths(s);
    EXPECT_EQ(l.u, l.v);
    for (double& c : s) c = size;
    EXPECT_FALSE(expect_screen_as_one_by_one(s));
    EXPECT_LE(scan_shape(s).flatness, size * 1e-15);  // the bilinear map's rounding
  }
}

}  // namespace
}  // namespace fb76
