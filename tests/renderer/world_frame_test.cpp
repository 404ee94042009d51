// The world's frames of surface points known on screen (renderer/world_frame.hpp) against the
// world patch's own (BezierPatch::frame): on the teapot's patches seen by random cameras, in
// perspective and orthographic projections, from tangents of any piece's size; and refused where
// frame() finds the point degenerate (the knob's apex, the bottom's centre).
#include "renderer/world_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "renderer/newell_format.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

// The patch's net through the projection's rows X, Y and E, as a patch of its own: its point
// and derivatives are the screen's, by the Bernstein sums (not the subdivision's pieces).
BezierPatch screen_net(const ScreenProjection& projection, const BezierPatch& world) {
  BezierPatch xye;
  for (int k = 0; k < 16; ++k) {
    const Vec4 q = projection.apply(world.p[k]);
    xye.p[k] = Vec3(q.x, q.y, q.z);
  }
  return xye;
}

// The frame on screen of a piece of `size` x `size` parameters about (u, v): its tangents are
// the patch's scaled by the piece's size.
ScreenFrame frame_on_screen(const BezierPatch& xye, Vec2 uv, Real size) {
  const SurfacePoint sp = xye.evaluate(uv.x, uv.y);
  return ScreenFrame{sp.position, sp.du * size, sp.dv * size};
}

// ... of a piece whose longer tangent spans `pixels` pixels (a scanned piece is 1 to 31 across):
// W pixels of X or Y a pixel, W = E in perspective, 1 in the orthographic projection.
ScreenFrame frame_of_piece(const BezierPatch& xye, Vec2 uv, Real pixels, Projection projection) {
  const SurfacePoint sp = xye.evaluate(uv.x, uv.y);
  const Real w = projection == Projection::perspective ? sp.position.z : 1;
  return frame_on_screen(xye, uv, pixels * w / std::max(glm::length(sp.du), glm::length(sp.dv)));
}

Camera random_camera(std::mt19937& rng, Projection projection) {
  std::uniform_real_distribution<double> angle(0, 2 * std::acos(-1.0)), height(-0.8, 0.8), distance(6, 40);
  const double a = angle(rng), h = height(rng), d = distance(rng);
  Camera c;
  c.eye = Vec3(d * std::cos(a) * std::sqrt(1 - h * h), d * std::sin(a) * std::sqrt(1 - h * h), 1.5 + d * h);
  c.look_at = Vec3(0.2, -0.1, 1.4);
  c.fov_degrees = std::uniform_real_distribution<double>(10, 60)(rng);
  c.ortho_height = std::uniform_real_distribution<double>(2, 12)(rng);
  c.projection = projection;
  return c;
}

double degrees_between(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180 / std::acos(-1.0);
}

struct Worst {
  double position = 0;  // of the distance, against the patch's extent
  double normal = 0;    // degrees
  int points = 0, refused = 0;
};

// Every teapot patch at points away from its edges, seen by `cameras` cameras of a projection.
Worst compare_on_the_teapot(Projection projection, int cameras, std::uint32_t seed) {
  const std::vector<BezierPatch> patches = read_newell_patches(test::fixture("newell-teapot.txt"));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> parameter(0.01, 0.99);
  std::uniform_real_distribution<double> pixels(0.5, 32);
  Worst worst;
  for (int c = 0; c < cameras; ++c) {
    const ScreenProjection view(random_camera(rng, projection), 512, 512);
    const WorldFrames frames(view);
    for (const BezierPatch& world : patches) {
      const BezierPatch xye = screen_net(view, world);
      for (int n = 0; n < 8; ++n) {
        Vec2 uv;
        uv.x = parameter(rng), uv.y = parameter(rng);  // in this order on every compiler
        BezierPatch::Frame got;
        if (frames.at(frame_of_piece(xye, uv, pixels(rng), projection), got) != FrameEnd::given) {
          ++worst.refused;
          continue;
        }
        const BezierPatch::Frame want = world.frame(uv.x, uv.y);
        worst.position = std::max(worst.position, glm::length(got.position - want.position) / 3.0);  // the teapot is ~3 across
        worst.normal = std::max(worst.normal, degrees_between(got.normal, want.normal));
        EXPECT_NEAR(glm::length(got.normal), 1.0, 1e-14);
        ++worst.points;
      }
    }
  }
  return worst;
}

// Measured (2026-12-24): in perspective the position 8.5e-15 of the teapot's size and the normal
// 7.9e-12 degrees at most, in the orthographic projection 8.3e-15 and 7.0e-12. The bounds are
// about ten times those (3.5 times for the position, a few units in the last place); a normal of
// the wrong sign is 180 degrees out, a point without its offset is units away.
void expect_the_patchs_frames(Projection projection, std::uint32_t seed, const char* name) {
  const Worst w = compare_on_the_teapot(projection, 12, seed);
  EXPECT_EQ(w.refused, 0);
  EXPECT_GT(w.points, 3000);
  EXPECT_LT(w.position, 3e-14);
  EXPECT_LT(w.normal, 8e-11);
  std::printf("%s: position %.2g of the size, normal %.2g degrees\n", name, w.position, w.normal);
}

TEST(WorldFrames, AreThePatchsFramesToRoundingInPerspective) {
  expect_the_patchs_frames(Projection::perspective, 1, "perspective");
}

TEST(WorldFrames, AreThePatchsFramesToRoundingInTheOrthographicProjection) {
  expect_the_patchs_frames(Projection::orthographic, 2, "orthographic");
}

// Where the patch collapses to a point (u = 0 on the knob and the bottom), frame() steps towards
// the patch's centre; the frame on screen is refused there, so that the shading does the same:
// the slope along the collapsed edge is zero in the world, and rounding on screen (the sums of
// four equal numbers of the point's size). So are tangents too short to tell from rounding.
TEST(WorldFrames, RefuseTheDegeneratePointsThatFrameSteps) {
  const std::vector<BezierPatch> patches = read_newell_patches(test::fixture("newell-teapot.txt"));
  const ScreenProjection view(Camera{.eye = Vec3(4, -14, 9), .look_at = Vec3(0, 0, 1.5)}, 512, 512);
  const WorldFrames frames(view);
  int degenerate = 0;
  for (const BezierPatch& world : patches) {
    const BezierPatch xye = screen_net(view, world);
    for (int j = 0; j <= 8; ++j) {
      const Vec2 uv(0, j / 8.0);
      const SurfacePoint sp = world.evaluate(uv.x, uv.y);
      const bool collapsed = !(glm::length(glm::cross(sp.dv, sp.du)) > 1e-12 * glm::length(sp.du) * glm::length(sp.dv));
      BezierPatch::Frame got{Vec3(7), Vec3(7)};
      const FrameEnd end = frames.at(frame_on_screen(xye, uv, 1), got);
      if (collapsed) {
        ++degenerate;
        EXPECT_NE(end, FrameEnd::given) << "the frame of a collapsed edge was given";
        EXPECT_EQ(got.position, Vec3(7)) << "a refused frame was written";
      }
      const Vec2 inside(0.5, j / 8.0);
      EXPECT_EQ(frames.at(frame_on_screen(xye, inside, 1), got), FrameEnd::given);
      EXPECT_EQ(frames.at(frame_on_screen(xye, inside, 1e-12), got), FrameEnd::short_tangent)
          << "tangents at the rounding's size";
    }
  }
  EXPECT_GT(degenerate, 8) << "no collapsed edge was tried";
}

}  // namespace
}  // namespace fb76
