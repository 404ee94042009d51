// A fragment's corners (renderer/fragment.hpp): a leaf's are its own; a scanned centre's are its
// pixel's on screen, at the parameters its derivatives give them, which map back onto the
// pixel's corners, and with no area on screen every one is the centre.
#include "renderer/fragment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

namespace fb76 {
namespace {

Fragment scanned(Vec2 uv, Vec2 ju, Vec2 jv) {
  Fragment f{7, 9, uv.x, uv.y, 3.5, {}};
  f.shape = ScannedCentre{Vec3(1), Vec3(0, 0, 1), ju, jv, FrameEnd::given};
  return f;
}

TEST(Fragment, ScannedCornersMapOntoThePixelsCorners) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> unit(0, 1), slope(-300, 300);
  for (int k = 0; k < 1000; ++k) {
    // Drawn one by one: the order of a constructor's arguments is the compiler's.
    Real draw[6];
    for (int i = 0; i < 6; ++i) draw[i] = i < 2 ? unit(rng) : slope(rng);
    const Vec2 uv(draw[0], draw[1]), ju(draw[2], draw[3]), jv(draw[4], draw[5]);
    const Fragment f = scanned(uv, ju, jv);
    const std::array<Vec2, 4> xy = f.corner_xy(), corners = f.corner_uv();
    ASSERT_TRUE(f.scanned());
    for (int c = 0; c < 4; ++c) {
      ASSERT_EQ(xy[c], Vec2(7.5, 9.5) + kPixelCorners[c]);
      // J (corner - uv) is the corner's offset on screen, to the rounding of J's inverse.
      const Vec2 d = corners[c] - uv;
      const Vec2 on_screen = ju * d.x + jv * d.y;
      const Real scale = 1 + (std::abs(ju.x) + std::abs(ju.y) + std::abs(jv.x) + std::abs(jv.y)) * 1e-2;
      ASSERT_NEAR(on_screen.x, kPixelCorners[c].x, 1e-9 * scale) << k;
      ASSERT_NEAR(on_screen.y, kPixelCorners[c].y, 1e-9 * scale) << k;
    }
    // Opposite corners lie opposite about the centre: each corner is uv plus or minus the same
    // offset, rounded once, and each difference here rounded once more (a few units in the last
    // place of the offset's size).
    for (int axis = 0; axis < 2; ++axis)
      for (const auto& [a, b] : {std::pair{0, 3}, std::pair{1, 2}}) {
        const Real there = corners[a][axis] - uv[axis], back = uv[axis] - corners[b][axis];
        ASSERT_NEAR(there, back, 1e-15 * (1 + std::abs(there))) << k;
      }
  }
}

TEST(Fragment, ScannedCornersWithNoAreaAreTheCentre) {
  const Vec2 uv(0.25, 0.75);
  for (const auto& [ju, jv] : {std::pair{Vec2(0), Vec2(0)}, std::pair{Vec2(2, 4), Vec2(1, 2)}}) {
    const Fragment f = scanned(uv, ju, jv);
    for (const Vec2& c : f.corner_uv()) EXPECT_EQ(c, uv);
  }
}

TEST(Fragment, ALeafsCornersAreItsOwn) {
  Fragment f{1, 2, 0.5, 0.5, 1, {}};
  LeafCorners& own = f.shape.emplace<LeafCorners>();
  own.xy = {Vec2(1, 2), Vec2(1.5, 2.25), Vec2(0.75, 2.5), Vec2(1.25, 3)};
  own.uv0 = Vec2(0.25, 0.5), own.uv1 = Vec2(0.375, 0.75);
  EXPECT_FALSE(f.scanned());
  EXPECT_EQ(f.centre(), nullptr);
  EXPECT_EQ(f.corner_xy(), own.xy);
  // In the order (u0, v0), (u0, v1), (u1, v0), (u1, v1).
  const std::array<Vec2, 4> square = {Vec2(0.25, 0.5), Vec2(0.25, 0.75), Vec2(0.375, 0.5), Vec2(0.375, 0.75)};
  EXPECT_EQ(f.corner_uv(), square);
}

TEST(Fragment, CornersFromAnotherArithmeticAreThePixelsOnScreenAndTheirOwnInUV) {
  Fragment f{7, 3, 0.5, 0.5, 1, {}};
  PixelCorners& given = f.shape.emplace<PixelCorners>();
  given.uv = {Vec2(0.1, 0.2), Vec2(0.15, 0.3), Vec2(0.2, 0.1), Vec2(0.3, 0.25)};
  EXPECT_FALSE(f.scanned()) << "its corners are counted where that arithmetic computed them";
  EXPECT_EQ(f.centre(), nullptr);
  const std::array<Vec2, 4> pixel = {Vec2(7, 3), Vec2(7, 4), Vec2(8, 3), Vec2(8, 4)};
  EXPECT_EQ(f.corner_xy(), pixel);
  EXPECT_EQ(f.corner_uv(), given.uv);
}

}  // namespace
}  // namespace fb76
