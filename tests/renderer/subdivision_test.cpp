// Subdivision terminates on every kind of awkward patch, writes no NaN, and clips correctly.
#include "renderer/subdivision.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emu/band_scheduler.hpp"
#include "renderer/screen_scene.hpp"
#include "support/reference_tracer.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

Camera front_camera() {
  Camera c;
  c.eye = Vec3(0, -10, 1);
  c.look_at = Vec3(0, 0, 1);
  c.up = Vec3(0, 0, 1);
  c.fov_degrees = 40;
  return c;
}

struct Outcome {
  SubdivisionCounts counts;
  std::vector<Fragment> fragments;
};

Outcome subdivide_all(const Scene& scene) {
  const ScreenScene screen(scene, 512, 512);
  Outcome out;
  for (const ScreenPatchEntry& p : screen.patches)
    subdivide(p.screen, PixelWindow{0, 512, 0, 512}, screen.clip(), out.counts,
              [&](const Fragment& f) { out.fragments.push_back(f); });
  return out;
}

void expect_sane(const Outcome& o) {
  for (const Fragment& f : o.fragments) {
    ASSERT_TRUE(f.x >= 0 && f.x < 512 && f.y >= 0 && f.y < 512);
    ASSERT_TRUE(std::isfinite(f.u) && std::isfinite(f.v) && std::isfinite(f.eye_depth));
    ASSERT_TRUE(f.u >= 0 && f.u <= 1 && f.v >= 0 && f.v <= 1);
  }
  // Each split adds one piece, so the work is bounded by what the picture can hold.
  EXPECT_LT(o.counts.splits, 4'000'000u);
}

TEST(Subdivision, AllControlPointsEqualTerminates) {
  BezierPatch point;
  point.p.fill(Vec3(0.2, 0, 1.1));
  const Outcome o = subdivide_all(test::scene_of(front_camera(), {point}));
  expect_sane(o);
  EXPECT_EQ(o.counts.splits, 0u);  // a point is under a pixel at once
  EXPECT_EQ(o.counts.capped, 0u);
}

TEST(Subdivision, CollapsedEdgeConeTerminatesWithValidNormals) {
  // A cone-like patch: row 0 collapsed to the apex, as at the teapot's lid and bottom.
  BezierPatch cone;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double r = i / 3.0 * 2, a = j / 3.0 * 1.5;
      cone.p[4 * i + j] = Vec3(r * std::cos(a) - 1, -r * std::sin(a), 2.5 - i / 3.0 * 2);
    }
  const Scene scene = test::scene_of(front_camera(), {cone});
  const Outcome o = subdivide_all(scene);
  expect_sane(o);
  EXPECT_EQ(o.counts.capped, 0u);
  EXPECT_GT(o.fragments.size(), 1000u);
  for (const Fragment& f : o.fragments) ASSERT_NEAR(glm::length(scene.objects[0].patches[0].normal(f.u, f.v)), 1, 1e-9);
}

TEST(Subdivision, EdgeOnPatchTerminatesAndCoversAlmostNothing) {
  // The plane y = 0 seen exactly edge-on from the side by an orthographic camera.
  Camera c;
  c.projection = Projection::orthographic;
  c.ortho_height = 4;
  c.eye = Vec3(-10, 0, 0);
  c.look_at = Vec3(0, 0, 0);
  const Outcome o = subdivide_all(test::scene_of(c, {test::flat_patch(Vec3(-1, 0, -1), Vec3(2, 0, 0), Vec3(0, 0, 2))}));
  expect_sane(o);
  EXPECT_EQ(o.counts.capped, 0u);
  EXPECT_LE(o.fragments.size(), 512u);  // at most one line of pixels
}

TEST(Subdivision, PatchEntirelyBehindTheEyeIsCulledAtOnce) {
  const Outcome o = subdivide_all(test::scene_of(front_camera(), {test::flat_patch(Vec3(-1, -20, 0), Vec3(2, 0, 0), Vec3(0, 0, 2))}));
  EXPECT_TRUE(o.fragments.empty());
  EXPECT_EQ(o.counts.splits, 0u);
}

TEST(Subdivision, PatchOutsideTheViewIsCulledAtOnce) {
  const Outcome o = subdivide_all(test::scene_of(front_camera(), {test::flat_patch(Vec3(40, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 2))}));
  EXPECT_TRUE(o.fragments.empty());
  EXPECT_EQ(o.counts.splits, 0u);
}

// A floor that reaches from behind the eye to far in front: the part behind is clipped, the
// part in front covers exactly what a ray tracer sees.
TEST(Subdivision, PatchCrossingTheEyePlaneIsClippedCorrectly) {
  Camera c;
  c.eye = Vec3(0.3, 0, 1);
  c.look_at = Vec3(0.3, 10, 0.2);
  c.up = Vec3(0, 0, 1);
  c.fov_degrees = 60;
  const Scene scene = test::scene_of(c, {test::flat_patch(Vec3(-6, -8, 0), Vec3(12, 0, 0), Vec3(0, 30, 0))});
  const Outcome o = subdivide_all(scene);
  expect_sane(o);
  EXPECT_EQ(o.counts.capped, 0u);

  std::vector<char> ours(512 * 512, 0);
  for (const Fragment& f : o.fragments) ours[f.y * 512 + f.x] = 1;
  const test::ReferenceTracer reference(scene, 512, 512);
  int covered = 0, unexplained = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const bool ref = reference.trace(x + 0.5, y + 0.5).has_value();
      covered += ref;
      if (ref == static_cast<bool>(ours[y * 512 + x])) continue;
      bool unsure = false;
      for (double d : {-0.1, 0.1})
        unsure = unsure || reference.trace(x + 0.5 + d, y + 0.5).has_value() != ref ||
                 reference.trace(x + 0.5, y + 0.5 + d).has_value() != ref;
      if (!unsure) ++unexplained;
    }
  EXPECT_GT(covered, 50000);
  EXPECT_EQ(unexplained, 0);
}

// A patch so large on screen that 32 halvings per axis cannot bring it under a pixel: the
// subdivision gives up on it at the cap, counts that, and finishes at once.
TEST(Subdivision, APatchThatCannotReachPixelSizeIsCappedAndCounted) {
  const Scene scene = test::scene_of(test::pixel_camera(), {test::flat_patch(Vec3(-1e12, -1e12, 0), Vec3(2e12, 0, 0), Vec3(0, 2e12, 0))});
  const Outcome o = subdivide_all(scene);
  EXPECT_GT(o.counts.capped, 0u);
  EXPECT_LT(o.counts.splits, 10'000u);
  EXPECT_TRUE(o.fragments.empty());
}

// On a tie of the control polygon's lengths (a square net, the same sums in the same order) the
// first split is along u: then the fragments of each half in u come out together, where a split
// along v first would interleave them. With either end of the subdivision.
TEST(Subdivision, AnExactTieOfTheLengthsSplitsAlongUFirst) {
  ScreenPatch square;  // u along x, v along y, 64 pixels each way, no centre on u or v = 1/2
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) square.p[4 * i + j] = Vec4(100 + i * 64.0 / 3, 100 + j * 64.0 / 3, 1, 1);
  const PixelWindow window{0, 512, 0, 512};
  for (const SubdivisionEnd end : {SubdivisionEnd::pixel, SubdivisionEnd::scan}) {
    SubdivisionCounts counts;
    std::vector<Fragment> out;
    subdivide(square, window, DepthClip{0, 2, false}, default_visits(window), counts,
              [&](const Fragment& f) { out.push_back(f); }, end);
    ASSERT_GE(out.size(), 64u * 64u);  // a centre on the edge two pieces share comes from both
    int u_changes = 0, v_changes = 0;  // how often the half of u, of v, changes along the fragments
    for (std::size_t k = 1; k < out.size(); ++k) {
      u_changes += (out[k].u < 0.5) != (out[k - 1].u < 0.5);
      v_changes += (out[k].v < 0.5) != (out[k - 1].v < 0.5);
    }
    EXPECT_EQ(u_changes, 1) << (end == SubdivisionEnd::scan ? "scan" : "pixel");
    EXPECT_GT(v_changes, 1);
  }
}

}  // namespace
}  // namespace fb76
