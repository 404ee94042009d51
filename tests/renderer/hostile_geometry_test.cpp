// Hostile geometry (docs/memory-and-bands.md, "The bound on work"): each scene renders within
// the stated bound on visits and Newton iterations, stores no non-finite value, and says what
// it dropped. The pictures are small (64 x 64, one band) so that even a scene at the bound is
// quick; the bound scales with the picture. Each runs with the subdivision ending at pixels and
// with the direct scan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "renderer/band_renderer.hpp"
#include "renderer/depth_range.hpp"
#include "renderer/input_error.hpp"
#include "renderer/work_bound.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

constexpr int kSize = 64;

// The band's planes in host memory: the renderer's port without the machine.
class PlanePort : public FrameBufferPort {
 public:
  std::uint16_t read_depth(int x, int line) override { return depth[at(x, line)]; }
  std::uint16_t read_intensity(int x, int line) override { return intensity[at(x, line)]; }
  void write_depth(int x, int line, std::uint16_t w) override { depth[at(x, line)] = w; }
  void write_intensity(int x, int line, std::uint16_t w) override { intensity[at(x, line)] = w; }
  std::vector<std::uint16_t> depth = std::vector<std::uint16_t>(kSize * kSize, 65535);
  std::vector<std::uint16_t> intensity = std::vector<std::uint16_t>(kSize * kSize, 0);

 private:
  static std::size_t at(int x, int line) {
    EXPECT_TRUE(x >= 0 && x < kSize && line >= 0 && line < kSize);
    return static_cast<std::size_t>(line) * kSize + static_cast<std::size_t>(x);
  }
};

struct Outcome {
  RenderStats stats;
  std::size_t patches = 0;
  int non_finite = 0;  // stored fragments with a non-finite parameter, depth or normal
};

Outcome render(const Scene& scene) {
  const ScreenScene screen(scene, kSize, kSize);
  const BandLayout layout(kSize, kSize, kSize);
  PlanePort port;
  Outcome o;
  o.patches = screen.patches.size();
  RenderHooks hooks;
  hooks.after_store = [&o](const StoredFragment& f) {
    const bool finite = std::isfinite(f.u) && std::isfinite(f.v) && std::isfinite(f.eye_depth) &&
                        std::isfinite(f.normal.x) && std::isfinite(f.normal.y) && std::isfinite(f.normal.z);
    o.non_finite += !finite;
  };
  render_band(screen, layout, 0, port, o.stats, hooks);
  return o;
}

// The bound the renderer promises for this picture, and what it did against it: a leaf has at
// most kNewtonStarts starts for its one centre, a scanned piece one start for each of at most
// (kScanSize + 1)^2 centres.
void expect_within_bound(const Outcome& o) {
  const std::uint64_t bound = visit_pool(kSize, kSize) + kVisitsPerPatch * o.patches;
  const auto steps = static_cast<std::uint64_t>(kNewtonSteps);
  EXPECT_LE(o.stats.subdivision.visits, bound);
  EXPECT_LE(o.stats.subdivision.newton_iterations,
            steps * (kNewtonStarts * o.stats.subdivision.leaves +
                     static_cast<std::uint64_t>((kScanSize + 1) * (kScanSize + 1)) * o.stats.subdivision.scanned));
  EXPECT_EQ(o.non_finite, 0);
}

class HostileGeometry : public testing::TestWithParam<SubdivisionEnd> {
 protected:
  Outcome render(Scene scene) const {
    scene.subdivision = GetParam();
    return fb76::render(scene);
  }
};

Camera perspective_camera() {
  Camera c;
  c.eye = Vec3(0, -10, 0);
  c.look_at = Vec3(0, 0, 0);
  c.up = Vec3(0, 0, 1);
  c.fov_degrees = 40;
  return c;
}

// A unit square facing the perspective camera, its point (i, j) replaced by `far_point`.
BezierPatch square_with(int i, int j, Vec3 far_point) {
  BezierPatch p = test::flat_patch(Vec3(-1, 0, -1), Vec3(2, 0, 0), Vec3(0, 0, 2));
  p.p[4 * i + j] = far_point;
  return p;
}

TEST_P(HostileGeometry, AllSixteenControlPointsEqual) {
  BezierPatch point;
  point.p.fill(Vec3(0.01, 0, 0.01));
  const Outcome o = render(test::scene_of(perspective_camera(), {point}));
  expect_within_bound(o);
  EXPECT_EQ(o.stats.subdivision.splits, 0u);
}

TEST_P(HostileGeometry, APatchCollapsedToALine) {
  BezierPatch line;
  for (int k = 0; k < 16; ++k) line.p[k] = Vec3(-1 + 2 * (k % 4) / 3.0, 0, 0.3);
  const Outcome o = render(test::scene_of(perspective_camera(), {line}));
  expect_within_bound(o);
  EXPECT_EQ(o.stats.subdivision.capped, 0u);
}

TEST_P(HostileGeometry, APatchThroughTheEye) {
  // A plane through the eye point (0, -10, 0), tilted so that it is seen from its near part.
  const BezierPatch p = test::flat_patch(Vec3(-3, -13, -3), Vec3(6, 0, 0), Vec3(0, 6, 1));
  const Outcome o = render(test::scene_of(perspective_camera(), {p}));
  expect_within_bound(o);
  EXPECT_EQ(o.stats.subdivision.bounded, 0u);
}

TEST_P(HostileGeometry, APatchWhollyBehindTheEye) {
  const BezierPatch p = test::flat_patch(Vec3(-1, -20, -1), Vec3(2, 0, 0), Vec3(0, 0, 2));
  const Outcome o = render(test::scene_of(perspective_camera(), {p}));
  expect_within_bound(o);
  EXPECT_EQ(o.stats.fragments, 0u);
  EXPECT_LE(o.stats.subdivision.visits, 1u);
}

TEST_P(HostileGeometry, APatchSpanningAMillionScreenWidths) {
  const Scene scene = test::scene_of(test::pixel_camera(kSize, kSize),
                                     {test::flat_patch(Vec3(-32e6, 0, 0), Vec3(64e6, 0, 0), Vec3(0, kSize, 0))});
  const Outcome o = render(scene);
  expect_within_bound(o);
  // 2^32 halvings bring 64e6 pixels under one: what is in the view is drawn whole, the rest culled.
  EXPECT_EQ(o.stats.subdivision.capped, 0u);
  EXPECT_EQ(o.stats.fragments_shaded, static_cast<std::uint64_t>(kSize * kSize));
}

TEST_P(HostileGeometry, APatchBeyondTheCapIsDroppedAndCounted) {
  const Scene scene = test::scene_of(test::pixel_camera(kSize, kSize),
                                     {test::flat_patch(Vec3(-32e12, 0, 0), Vec3(64e12, 0, 0), Vec3(0, kSize, 0))});
  const Outcome o = render(scene);
  expect_within_bound(o);
  EXPECT_GT(o.stats.subdivision.capped, 0u);
}

// A control point 10^12 (or 10^30) times farther than the others, which lie at denormal
// distances from the origin: the surface near it cannot be brought under a pixel in reasonable
// time, so the bound is what stops the work, and it says so.
TEST_P(HostileGeometry, OneControlPointAtTenToTheTwelveAmongDenormals) {
  BezierPatch p;
  const Real tiny = std::numeric_limits<Real>::denorm_min() * 1000;
  for (int k = 0; k < 16; ++k) p.p[k] = Vec3((k % 4) * tiny, (k / 4) * tiny, 0);
  p.p[5] = Vec3(0, 1.1e12, 0);
  Camera c = perspective_camera();
  c.eye = Vec3(0, -0.5, 1.2), c.look_at = Vec3(0, 8, 0);
  const Outcome o = render(test::scene_of(c, {p}));
  expect_within_bound(o);
}

TEST_P(HostileGeometry, APlaneWithOneControlPointPulledToTenToTheTwelve) {
  // The fuzzed case: before the bound it took 630 million subdivision steps.
  Camera c = perspective_camera();
  c.eye = Vec3(0, -0.5, 1.2), c.look_at = Vec3(0, 8, 0), c.fov_degrees = 50;
  BezierPatch p = test::flat_patch(Vec3(-4, 0, 0), Vec3(8, 0, 0), Vec3(0, 32, 0));
  p.p[5].y = 1.1e12;
  const Outcome o = render(test::scene_of(c, {p}));
  expect_within_bound(o);
  EXPECT_GT(o.stats.subdivision.bounded + o.stats.subdivision.capped, 0u);
  EXPECT_GT(o.stats.fragments_shaded, 0u);  // what the bound allowed is drawn
}

TEST_P(HostileGeometry, OneControlPointAtTheEdgeOfDoubleArithmetic) {
  const Outcome o = render(test::scene_of(perspective_camera(), {square_with(1, 1, Vec3(0, 1e308, 0))}));
  expect_within_bound(o);
}

TEST_P(HostileGeometry, ControlPointsBeyondDoubleArithmeticAreAnError) {
  BezierPatch p = square_with(1, 1, Vec3(0, 1e308, 0));
  p.p[10] = Vec3(0, -1e308, 0);  // the eye depths span 2e308: more than a double holds
  const Scene scene = test::scene_of(perspective_camera(), {p});
  try {
    render(scene);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test: its control points' eye depths reach 1e+308, those of test -1e+308: "
                                         "too wide a span to render"),
              std::string::npos)
        << e.what();
  }
}

// A hundred thousand patches, each a thirtieth of a pixel across, over the picture (a million
// take 900 MB of patches and their screen nets: too much for a unit test under AddressSanitizer;
// the work per patch is the same).
TEST_P(HostileGeometry, ManyTinyPatches) {
  std::vector<BezierPatch> patches;
  for (int k = 0; k < 100'000; ++k) {
    const Real x = (k % 320) * 0.2 + 0.49, y = (k / 320) * 0.2 + 0.49;  // every fifth holds a centre
    patches.push_back(test::flat_patch(Vec3(x, y, 0), Vec3(0.03, 0, 0), Vec3(0, 0.03, 0)));
  }
  const Outcome o = render(test::scene_of(test::pixel_camera(kSize, kSize), std::move(patches)));
  expect_within_bound(o);
  EXPECT_EQ(o.stats.subdivision.bounded, 0u);
  EXPECT_GT(o.stats.fragments_shaded, 0u);
}

TEST_P(HostileGeometry, TenThousandObjects) {
  Scene scene = test::scene_of(test::pixel_camera(kSize, kSize), {});
  scene.objects.clear();
  for (int k = 0; k < 10'000; ++k) {
    const Real x = (k % 100) * 0.64, y = (k / 100) * 0.64;
    scene.objects.push_back(
        SceneObject{"object " + std::to_string(k), {test::flat_patch(Vec3(x, y, 0), Vec3(0.5, 0, 0), Vec3(0, 0.5, 0))}, 0.8, nullptr});
  }
  const Outcome o = render(scene);
  expect_within_bound(o);
  EXPECT_EQ(o.stats.subdivision.bounded, 0u);
  EXPECT_GT(o.stats.fragments_shaded, 1000u);
}

TEST_P(HostileGeometry, NearAndFarPlanesThatCoincide) {
  Scene scene = test::scene_of(perspective_camera(), {square_with(0, 0, Vec3(-1, 0, -1))});
  scene.near = 10, scene.far = 10;
  const Outcome o = render(scene);
  expect_within_bound(o);
  EXPECT_GT(o.stats.fragments_shaded, 0u);  // the square at eye depth 10 lies in the range
}

TEST_P(HostileGeometry, AUserNearIsKeptAndAnAutomaticOneIsExplained) {
  Scene scene = test::scene_of(perspective_camera(), {square_with(0, 0, Vec3(-1, 0, -1))});
  scene.near = 1, scene.far = 1e6;
  const DepthRange user = choose_depth_range(scene, ScreenProjection(scene.camera, kSize, kSize));
  EXPECT_EQ(user.mapping.near, 1);
  EXPECT_TRUE(user.note.empty());
  // A ground plane reaching behind the eye: near goes just in front of it, and the note says so.
  Scene ground = test::scene_of(perspective_camera(),
                                {test::flat_patch(Vec3(-1e6, -1e6, -1), Vec3(2e6, 0, 0), Vec3(0, 2e6, 0))});
  const DepthRange automatic = choose_depth_range(ground, ScreenProjection(ground.camera, kSize, kSize));
  EXPECT_GT(automatic.mapping.near, 0);
  EXPECT_LT(automatic.mapping.near, 2);  // the picture's own objects, 10 units away, stay visible
  EXPECT_NE(automatic.note.find("behind the eye"), std::string::npos) << automatic.note;
}

INSTANTIATE_TEST_SUITE_P(EndingAt, HostileGeometry, testing::Values(SubdivisionEnd::pixel, SubdivisionEnd::scan),
                         [](const testing::TestParamInfo<SubdivisionEnd>& p) { return subdivision_end_name(p.param); });

}  // namespace
}  // namespace fb76
