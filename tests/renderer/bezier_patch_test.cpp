#include "renderer/bezier_patch.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/newell_format.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

TEST(BezierPatch, InterpolatesItsCornersAndFlatPatchesAreExact) {
  const BezierPatch flat = test::flat_patch(Vec3(1, 2, 3), Vec3(4, 0, 0), Vec3(0, 5, 0));
  EXPECT_EQ(flat.evaluate(0, 0).position, Vec3(1, 2, 3));
  EXPECT_EQ(flat.evaluate(1, 1).position, Vec3(5, 7, 3));
  const SurfacePoint mid = flat.evaluate(0.25, 0.75);
  EXPECT_NEAR(glm::distance(mid.position, Vec3(2, 5.75, 3)), 0, 1e-12);
  EXPECT_NEAR(glm::distance(mid.du, Vec3(4, 0, 0)), 0, 1e-12);
  EXPECT_NEAR(glm::distance(mid.dv, Vec3(0, 5, 0)), 0, 1e-12);
  // dP/dv x dP/du = (0,5,0) x (4,0,0) = (0,0,-20).
  EXPECT_NEAR(glm::distance(flat.normal(0.3, 0.6), Vec3(0, 0, -1)), 0, 1e-12);
}

class TeapotPatches : public ::testing::Test {
 protected:
  std::vector<BezierPatch> patches = read_newell_patches(test::fixture("newell-teapot.txt"));
};

TEST_F(TeapotPatches, NormalIsAUnitVectorEverywhereIncludingDegenerateCorners) {
  for (std::size_t k = 0; k < patches.size(); ++k)
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        const Vec3 n = patches[k].normal(i / 8.0, j / 8.0);
        ASSERT_NEAR(glm::length(n), 1, 1e-9) << "patch " << k + 1 << " at " << i / 8.0 << ", " << j / 8.0;
      }
}

TEST_F(TeapotPatches, NormalsAtTheLidApexAndBottomCentrePointAlongTheAxis) {
  // Patches 21-24 (the knob) collapse row 0 to the apex (0, 0, 3.15); 29-32 (the bottom)
  // collapse row 0 to the centre (0, 0, 0) (see fixtures/newell-teapot.txt).
  for (int k = 20; k < 24; ++k)
    for (double v : {0.0, 0.3, 1.0}) {
      ASSERT_NEAR(glm::distance(patches[k].evaluate(0, v).position, Vec3(0, 0, 3.15)), 0, 1e-12);
      EXPECT_GT(patches[k].normal(0, v).z, 0.999) << "patch " << k + 1;
    }
  for (int k = 28; k < 32; ++k)
    for (double v : {0.0, 0.3, 1.0}) {
      ASSERT_NEAR(glm::distance(patches[k].evaluate(0, v).position, Vec3(0, 0, 0)), 0, 1e-12);
      EXPECT_LT(patches[k].normal(0, v).z, -0.999) << "patch " << k + 1;
    }
}

TEST_F(TeapotPatches, NormalsPointOutOfTheBodyLidAndBottom) {
  // Those parts are star-shaped about a point on the axis inside the pot (the rim's lip and the
  // knob's neck curl back, so they are not; the apex test above covers the knob's top).
  const Vec3 inside(0, 0, 1.5);
  for (int k : {4, 5, 6, 7, 8, 9, 10, 11, 24, 25, 26, 27, 28, 29, 30, 31})
    for (double u : {0.1, 0.5, 0.9})
      for (double v : {0.1, 0.5, 0.9}) {
        const Vec3 p = patches[k].evaluate(u, v).position;
        EXPECT_GT(glm::dot(patches[k].normal(u, v), p - inside), 0) << "patch " << k + 1;
      }
}

TEST(BezierPatch, AWhollyDegeneratePatchHasAZeroNormalNotNaN) {
  BezierPatch point;
  point.p.fill(Vec3(1, 1, 1));
  const Vec3 n = point.normal(0.5, 0.5);
  EXPECT_EQ(n, Vec3(0, 0, 0));
}

}  // namespace
}  // namespace fb76
