// The viewer's orbit about the look-at point: the zero pose is the scene's camera exactly, a
// pose keeps the look-at point and the up vector, turns and dollies the arm as asked, and the
// limits keep the eye short of the poles and outside the scene's control points.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "renderer/orbit_pose.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

Scene teapot() { return read_scene(test::fixture("scenes/teapot.toml")); }

Real elevation_of(const Camera& c) {
  const Vec3 arm = glm::normalize(c.eye - c.look_at);
  return std::asin(glm::dot(arm, glm::normalize(c.up))) * 180 / std::numbers::pi;
}

TEST(Orbit, TheZeroPoseIsTheScenesCameraBitForBit) {
  const Scene scene = teapot();
  const Camera c = Orbit(scene).camera(OrbitPose{});
  EXPECT_EQ(c.eye, scene.camera.eye);
  EXPECT_EQ(c.look_at, scene.camera.look_at);
  EXPECT_EQ(c.up, scene.camera.up);
}

TEST(Orbit, TurnsAndDolliesAboutTheLookAtPoint) {
  const Scene scene = teapot();
  const Orbit orbit(scene);
  const Vec3 arm = scene.camera.eye - scene.camera.look_at;
  const Camera c = orbit.camera({90, 10, 1.5});
  EXPECT_EQ(c.look_at, scene.camera.look_at);
  EXPECT_EQ(c.up, scene.camera.up);
  const Vec3 moved = c.eye - c.look_at;
  EXPECT_NEAR(glm::length(moved), 1.5 * glm::length(arm), 1e-9);
  EXPECT_NEAR(elevation_of(c), orbit.start_elevation_degrees() + 10, 1e-9);
  // A quarter turn counter-clockwise about +Z: the horizontal parts are perpendicular, and the
  // new one is the old one turned left.
  const Vec3 a(arm.x, arm.y, 0), b(moved.x, moved.y, 0);
  EXPECT_NEAR(glm::dot(glm::normalize(a), glm::normalize(b)), 0, 1e-12);
  EXPECT_GT(glm::cross(a, b).z, 0);
}

TEST(Orbit, StopsShortOfThePoles) {
  const Scene scene = teapot();
  const Orbit orbit(scene);
  EXPECT_NEAR(elevation_of(orbit.camera({0, 500, 1})), 90 - Orbit::kPoleMarginDegrees, 1e-9);
  EXPECT_NEAR(elevation_of(orbit.camera({0, -500, 1})), -90 + Orbit::kPoleMarginDegrees, 1e-9);
  const OrbitPose inside{12.5, 3.25, 0.75};
  EXPECT_EQ(orbit.clamped(inside), inside);  // exactly as given
  const OrbitPose once = orbit.clamped({0, 500, 1});
  EXPECT_EQ(orbit.clamped(once), once);
}

TEST(Orbit, TheEyeStaysOutsideTheControlPoints) {
  const Scene scene = teapot();
  const Orbit orbit(scene);
  const Camera c = orbit.camera({30, 0, 0});  // asked to go through the look-at point
  const Real d = glm::length(c.eye - c.look_at);
  EXPECT_GT(orbit.min_distance(), 0);
  EXPECT_LT(orbit.min_distance(), 1);
  for (const SceneObject& object : scene.objects)
    for (const BezierPatch& patch : object.patches)
      for (const Vec3& p : patch.p) EXPECT_LT(glm::length(p - c.look_at), d);
  EXPECT_EQ(orbit.clamped({0, 0, 1000}).distance, orbit.max_distance());
}

TEST(Orbit, PoseTextReadsBackExactly) {
  const OrbitPose pose{1.0 / 3, -7.1, 0.1 + 0.2};
  EXPECT_EQ(parse_orbit_pose(orbit_pose_text(pose)), pose);
  EXPECT_EQ(parse_orbit_pose("30,10"), (OrbitPose{30, 10, 1}));
  for (const char* bad : {"", "30", "30,", "a,b", "1,2,3,4", "1,2,0", "1,2,-1", "1,2,inf", "1;2"})
    EXPECT_FALSE(parse_orbit_pose(bad)) << bad;
}

}  // namespace
}  // namespace fb76
