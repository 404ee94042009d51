// Four frames of a patch at once in lanes (BezierPatch::frames, renderer/patch_frames.hpp): each
// is BezierPatch::frame's bit for bit, with the same operations counted, on random patches and on
// the teapot's, at their degenerate corners too; the lanes' own answers are frame()'s wherever
// they do not hand a point back to it; only the counted points are counted; both widths agree.
#include "renderer/patch_frames.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "renderer/lane_builds.hpp"
#include "renderer/bezier_patch.hpp"
#include "renderer/newell_format.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

BezierPatch random_patch(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-5, 5);
  BezierPatch patch;
  for (Vec3& q : patch.p) q.x = coordinate(rng), q.y = coordinate(rng), q.z = coordinate(rng);  // in this order
  return patch;
}

// A fragment's corners lie about its centre and may reach past the patch's parameter square.
std::array<Vec2, 4> random_points(std::mt19937& rng) {
  std::uniform_real_distribution<double> parameter(-0.2, 1.2);
  std::array<Vec2, 4> uv;
  for (Vec2& p : uv) p.x = parameter(rng), p.y = parameter(rng);
  return uv;
}

PatchFramesIn lanes_in(const BezierPatch& patch, const std::array<Vec2, 4>& uv) {
  PatchFramesIn in;
  for (int q = 0; q < 16; ++q)
    for (int c = 0; c < 3; ++c) in.net[c][q] = patch.p[q][c];
  for (int k = 0; k < 4; ++k) in.u[k] = uv[k].x, in.v[k] = uv[k].y;
  return in;
}

struct LaneCount {
  int own = 0, handed_back = 0;  // lanes whose frame is the lanes' own, and those frame() made
};

// frames() of the first `count` points against frame() at each, and the lanes' own answers
// against frame()'s wherever they are not handed back to it.
void expect_frames_as_frame(const BezierPatch& patch, const std::array<Vec2, 4>& uv, LaneCount& lanes,
                            int count = 4) {
  FloatOps together, alone;
  const std::array<BezierPatch::Frame, 4> f = patch.frames(uv, together, count);
  PatchFramesOut out;
  patch_frames(lanes_in(patch, uv), out);
  for (int k = 0; k < count; ++k) {
    const BezierPatch::Frame one = patch.frame(uv[k].x, uv[k].y, alone);
    ASSERT_TRUE(same_bits(f[k].position, one.position)) << "point " << k << " at " << uv[k].x << ", " << uv[k].y;
    ASSERT_TRUE(same_bits(f[k].normal, one.normal)) << "point " << k << " at " << uv[k].x << ", " << uv[k].y;
    if (out.degenerate[k]) {
      ++lanes.handed_back;
      continue;
    }
    ++lanes.own;
    const Vec3 position(out.position[0][k], out.position[1][k], out.position[2][k]);
    const Vec3 normal(out.normal[0][k], out.normal[1][k], out.normal[2][k]);
    ASSERT_TRUE(same_bits(position, one.position) && same_bits(normal, one.normal)) << "lane " << k;
  }
  ASSERT_EQ(together, alone);
}

TEST(PatchFrames, AreFrameBitForBitOnRandomPatches) {
  std::mt19937 rng(5);
  LaneCount lanes;
  for (int n = 0; n < 2000; ++n) {
    const BezierPatch patch = random_patch(rng);  // before its points, on every compiler
    expect_frames_as_frame(patch, random_points(rng), lanes);
  }
  EXPECT_EQ(lanes.handed_back, 0) << "a random patch is not degenerate: every frame is the lanes' own";
}

TEST(PatchFrames, OnlyTheCountedPointsAreCountedAndTaken) {
  std::mt19937 rng(8);
  LaneCount lanes;
  for (int count = 1; count <= 4; ++count)
    for (int n = 0; n < 50; ++n) {
      const BezierPatch patch = random_patch(rng);
      expect_frames_as_frame(patch, random_points(rng), lanes, count);
    }
  EXPECT_EQ(lanes.own, 50 * (1 + 2 + 3 + 4));
  FloatOps tally;
  EXPECT_THROW(random_patch(rng).frames(random_points(rng), tally, 0), std::invalid_argument);
  EXPECT_THROW(random_patch(rng).frames(random_points(rng), tally, 5), std::invalid_argument);
}

TEST(PatchFrames, AreFrameBitForBitOnTheTeapotWithItsDegenerateCorners) {
  const std::vector<BezierPatch> patches = read_newell_patches(test::fixture("newell-teapot.txt"));
  LaneCount lanes;
  for (const BezierPatch& patch : patches)
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; j += 4) {
        // A row of four points, the first at the edge u = 0 (the knob's apex, the bottom's centre).
        std::array<Vec2, 4> uv;
        for (int k = 0; k < 4; ++k) uv[k] = Vec2(k / 8.0, (i + j) / 16.0);
        expect_frames_as_frame(patch, uv, lanes);
      }
  EXPECT_GT(lanes.handed_back, 0) << "no point took frame()'s step: the degenerate lanes were not tried";
  EXPECT_GT(lanes.own, 10 * lanes.handed_back) << "the lanes answered for too few points";
}

TEST(PatchFrames, BothWidthsAgreeBitForBit) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  std::mt19937 rng(9);
  for (int n = 0; n < 2000; ++n) {
    const BezierPatch patch = random_patch(rng);
    const std::array<Vec2, 4> uv = random_points(rng);
    const PatchFramesIn in = lanes_in(patch, uv);
    PatchFramesOut two, four;
    patch_frames_2(in, two);
    patch_frames_4(in, four);
    ASSERT_EQ(std::memcmp(two.position, four.position, sizeof two.position), 0);
    ASSERT_EQ(std::memcmp(two.normal, four.normal, sizeof two.normal), 0);
    ASSERT_EQ(std::memcmp(two.degenerate, four.degenerate, sizeof two.degenerate), 0);
  }
}

}  // namespace
}  // namespace fb76
