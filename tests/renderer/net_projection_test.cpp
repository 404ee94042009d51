// A piece's control points projected in lanes (renderer/net_projection.hpp): at both widths
// each (X/W, Y/W) is the quotient taken alone, bit for bit, and the box is, bit for bit, what
// std::min and std::max make of the points in turn with a zero bound as +0; a point that is not
// a number (W = 0 over X = 0) is passed over by the box as it is by them, and an infinite one
// (W = 0 under X = 1) is not.
#include "renderer/net_projection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "renderer/lane_builds.hpp"

namespace fb76 {
namespace {

struct Projected {
  double screen[32];
  NetBox box;
};

Projected one_by_one(const double (&net)[64]) {
  Projected p;
  p.box = {std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
           std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  for (int k = 0; k < 16; ++k) {
    const double x = net[4 * k] / net[4 * k + 3], y = net[4 * k + 1] / net[4 * k + 3];
    p.screen[2 * k] = x, p.screen[2 * k + 1] = y;
    p.box.x_min = std::min(p.box.x_min, x), p.box.x_max = std::max(p.box.x_max, x);
    p.box.y_min = std::min(p.box.y_min, y), p.box.y_max = std::max(p.box.y_max, y);
  }
  p.box.x_min += 0.0, p.box.x_max += 0.0, p.box.y_min += 0.0, p.box.y_max += 0.0;  // -0 is +0
  return p;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_as_one_by_one(const double (&net)[64]) {
  const Projected expected = one_by_one(net);
  for (auto project : {project_net_2, project_net_4}) {
    if (project == project_net_4 && !avx2_lanes_available()) continue;
    Projected got;
    got.box = project(net, got.screen);
    ASSERT_EQ(std::memcmp(got.screen, expected.screen, sizeof got.screen), 0);
    EXPECT_TRUE(same_bits(got.box.x_min, expected.box.x_min)) << got.box.x_min << " " << expected.box.x_min;
    EXPECT_TRUE(same_bits(got.box.x_max, expected.box.x_max)) << got.box.x_max << " " << expected.box.x_max;
    EXPECT_TRUE(same_bits(got.box.y_min, expected.box.y_min)) << got.box.y_min << " " << expected.box.y_min;
    EXPECT_TRUE(same_bits(got.box.y_max, expected.box.y_max)) << got.box.y_max << " " << expected.box.y_max;
  }
}

TEST(NetProjection, IsEachPointsQuotientAndTheirBox) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coordinate(-3000, 3000), weight(0.01, 40);
  for (int k = 0; k < 5000; ++k) {
    double net[64];
    for (int q = 0; q < 16; ++q)
      net[4 * q] = coordinate(rng), net[4 * q + 1] = coordinate(rng), net[4 * q + 2] = coordinate(rng),
      net[4 * q + 3] = weight(rng);
    expect_as_one_by_one(net);
  }
}

// Zeros of both signs in either order, odd and even points: the bounds come out +0, whichever
// zero came first (std::min keeps the first of two equal numbers).
TEST(NetProjection, AZeroBoundIsPlusZeroAtEitherWidth) {
  for (int first = 0; first < 16; ++first) {
    double net[64];
    for (int q = 0; q < 16; ++q) net[4 * q] = 1, net[4 * q + 1] = -1, net[4 * q + 2] = 0, net[4 * q + 3] = 1;
    net[4 * first] = -0.0, net[4 * ((first + 1) % 16)] = 0.0;  // a -0, then a +0 in the next lane
    net[4 * first + 1] = 0.0, net[4 * ((first + 3) % 16) + 1] = -0.0;
    expect_as_one_by_one(net);
    Projected got;
    got.box = project_net(net, got.screen);
    EXPECT_TRUE(same_bits(got.box.x_min, 0.0));
    EXPECT_TRUE(same_bits(got.box.y_max, 0.0));
  }
}

// W = 0 under X = 1 and Y = -1 is (+inf, -inf): the box reaches to it.
TEST(NetProjection, AnInfinitePointBoundsTheBox) {
  double net[64];
  for (int q = 0; q < 16; ++q) net[4 * q] = q, net[4 * q + 1] = q, net[4 * q + 2] = 0, net[4 * q + 3] = 1;
  net[4 * 5] = 1, net[4 * 5 + 1] = -1, net[4 * 5 + 3] = 0;
  expect_as_one_by_one(net);
  Projected got;
  got.box = project_net(net, got.screen);
  EXPECT_EQ(got.box.x_max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(got.box.y_min, -std::numeric_limits<double>::infinity());
}

// Every point but one a 0/0: the box is that one point, on either lane of either width.
TEST(NetProjection, PointsThatAreNotNumbersAreLeftOutOfTheBox) {
  for (int only = 0; only < 16; ++only) {
    double net[64] = {};
    net[4 * only] = 3, net[4 * only + 1] = -5, net[4 * only + 3] = 2;
    expect_as_one_by_one(net);
    Projected got;
    got.box = project_net(net, got.screen);
    EXPECT_EQ(got.box.x_min, 1.5);
    EXPECT_EQ(got.box.x_max, 1.5);
    EXPECT_EQ(got.box.y_min, -2.5);
    EXPECT_EQ(got.box.y_max, -2.5);
    EXPECT_TRUE(std::isnan(got.screen[only == 0 ? 2 : 0]));
  }
}

}  // namespace
}  // namespace fb76
