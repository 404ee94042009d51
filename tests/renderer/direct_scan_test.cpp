// The direct scan (--subdivision scan) against the 1976 subdivision to pixels: the same pixel
// centres covered by the same patches, at the same surface points, and the same pictures where
// no texture is filtered; and it scans most of a real picture (else it would save nothing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>
#include <variant>

#include "emu/band_scheduler.hpp"
#include "renderer/fragment_shader.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/subdivision.hpp"
#include "renderer/subdivision_in.hpp"
#include "renderer/world_frame.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

using test::fixture;

// Of each (patch, pixel) the subdivision covers, the nearest surface point.
struct Seen {
  Real u, v, eye_depth;
};
using Coverage = std::map<std::tuple<std::size_t, int, int>, Seen>;

struct Subdivided {
  Coverage coverage;
  SubdivisionCounts counts;
};

Subdivided subdivide_scene(const Scene& scene, SubdivisionEnd end) {
  const ScreenScene screen(scene, 512, 512);
  const PixelWindow window{0, 512, 0, 512};
  Subdivided run;
  for (std::size_t k = 0; k < screen.patches.size(); ++k)
    subdivide(screen.patches[k].screen, window, screen.clip(), default_visits(window), run.counts,
              [&](const Fragment& f) {
                const auto [at, fresh] = run.coverage.try_emplace({k, f.x, f.y}, Seen{f.u, f.v, f.eye_depth});
                if (!fresh && f.eye_depth < at->second.eye_depth) at->second = Seen{f.u, f.v, f.eye_depth};
              },
              end);
  return run;
}

struct Agreement {
  int only_pixel = 0, only_scan = 0;
  Real max_uv = 0, max_depth = 0;  // the largest differences where both cover (the depth's relative)
};

Agreement compare(const Coverage& pixel, const Coverage& scan) {
  Agreement a;
  for (const auto& [key, p] : pixel) {
    const auto s = scan.find(key);
    if (s == scan.end()) {
      ++a.only_pixel;
      continue;
    }
    a.max_uv = std::max({a.max_uv, std::abs(p.u - s->second.u), std::abs(p.v - s->second.v)});
    a.max_depth = std::max(a.max_depth, std::abs(p.eye_depth - s->second.eye_depth) / p.eye_depth);
  }
  for (const auto& entry : scan) a.only_scan += !pixel.contains(entry.first);
  return a;
}

// Every (patch, pixel) pair either way, at the same point: Newton meets the same goal (10^-9
// pixel) on the same surface from different starts, so the two points differ by what the goal
// leaves. Measured (2026-12-15): (u, v) 6.5 x 10^-10 at most, the eye depth 5.5 x 10^-11 of
// itself (the teapot's silhouettes, where the depth is steepest on screen; a depth code there is
// 3 x 10^-6 of it); the bounds are three times those.
void expect_the_same_coverage(const char* name) {
  SCOPED_TRACE(name);
  const Scene scene = read_scene(fixture(std::string("scenes/") + name));
  const Subdivided pixel = subdivide_scene(scene, SubdivisionEnd::pixel);
  const Subdivided scan = subdivide_scene(scene, SubdivisionEnd::scan);
  const Agreement a = compare(pixel.coverage, scan.coverage);
  EXPECT_EQ(a.only_pixel, 0);
  EXPECT_EQ(a.only_scan, 0);
  EXPECT_LT(a.max_uv, 2e-9);
  EXPECT_LT(a.max_depth, 2e-10);
  EXPECT_GT(pixel.coverage.size(), 20000u);
  // Most of the picture is scanned: far fewer pieces looked at, fewer Newton steps.
  EXPECT_GT(scan.counts.scanned, 0u);
  EXPECT_LT(scan.counts.visits * 5, pixel.counts.visits);
  EXPECT_LT(scan.counts.newton_iterations, pixel.counts.newton_iterations);
}

// One test for the scenes: each process of the suite starts the program's libraries anew. (The
// close-up, 527,000 centres, agrees as well; it is left out for the time it takes under the
// sanitizers.)
TEST(DirectScan, CoversTheSameCentresAtTheSamePointsOnFourScenes) {
  for (const char* name : {"teapot.toml", "fig5-anamorphic.toml", "fig9b-textured-highlights.toml",
                           "plane-zoneplate.toml"})
    expect_the_same_coverage(name);
}

// Random patches under perspective: a grid of control points 30 to 130 pixels across, sheared,
// twisted and bulged by up to a few pixels, a third of them folded over, each at its own eye
// depth changing by up to a fifth across it, along u, along v and with their product (so that W
// is not a product of a function of u and one of v). The scan skips a centre only where its
// pieces' hulls say no point of them comes near (renderer/subdivision.cpp, NetHull), and starts
// Newton from guesses; any centre so lost, or found twice, shows here.
ScreenPatch random_patch(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const double size = 30 + 100 * unit(rng), x0 = 100 + 250 * unit(rng), y0 = 100 + 250 * unit(rng);
  const double shear = 0.6 * sym(rng), twist = 0.4 * sym(rng), bulge = 6 * sym(rng), depth = 20 + 30 * unit(rng);
  const double tilt_u = 0.2 * sym(rng), tilt_v = 0.2 * sym(rng), tilt_uv = 0.2 * sym(rng);
  const double fold = unit(rng) < 0.3 ? 1.5 : 0;  // x then turns back at u = 1/3: a fold on screen
  ScreenPatch net;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double u = i / 3.0, v = j / 3.0;
      const double jitter_x = 1.5 * sym(rng), jitter_y = 1.5 * sym(rng);
      const double x = x0 + size * (u - fold * u * u + shear * v + twist * u * v) + bulge * u * (1 - u) * 4 + jitter_x;
      const double y = y0 + size * v + bulge * v * (1 - v) * 4 * sym(rng) + jitter_y;
      const double w = depth * (1 + tilt_u * u + tilt_v * v + tilt_uv * u * v);
      net.p[4 * i + j] = Vec4(x * w, y * w, w, w);
    }
  return net;
}

TEST(DirectScan, CoversTheSameCentresAsThePixelSubdivisionOnRandomPatches) {
  std::mt19937 rng(1976);
  const PixelWindow window{0, 512, 0, 512};
  const DepthClip clip{1, 1000, true};
  std::size_t covered = 0;
  SubdivisionCounts scanned_counts;
  for (int trial = 0; trial < 200; ++trial) {
    const ScreenPatch net = random_patch(rng);
    Coverage by_end[2];
    SubdivisionCounts counts[2];
    for (const SubdivisionEnd end : {SubdivisionEnd::pixel, SubdivisionEnd::scan}) {
      Coverage& c = by_end[end == SubdivisionEnd::scan];
      subdivide(net, window, clip, default_visits(window), counts[end == SubdivisionEnd::scan],
                [&](const Fragment& f) {
                  const auto [at, fresh] = c.try_emplace({0, f.x, f.y}, Seen{f.u, f.v, f.eye_depth});
                  if (!fresh && f.eye_depth < at->second.eye_depth) at->second = Seen{f.u, f.v, f.eye_depth};
                },
                end);
    }
    const Agreement a = compare(by_end[0], by_end[1]);
    ASSERT_EQ(a.only_pixel, 0) << "trial " << trial;
    ASSERT_EQ(a.only_scan, 0) << "trial " << trial;
    EXPECT_LT(a.max_uv, 2e-9) << "trial " << trial;
    covered += by_end[0].size();
    scanned_counts += counts[1];
  }
  EXPECT_GT(covered, 500000u);
  EXPECT_GT(scanned_counts.scanned, 10000u);  // most of it scanned
  EXPECT_GT(scanned_counts.leaves, 100u);     // and some of it at folds or silhouettes
}

// A scanned centre brings the world's point and normal, which its Newton's lanes map back from
// the surface's point and tangents on screen, and they are the world patch's frame at its
// (u, v) to rounding; the subdivision to pixels brings none (the 1976 program evaluated the
// patch at each fragment), and a clip without the map to the world none either. Measured (2026-12-24), the plain
// teapot: the position 3.2e-15 of the teapot's size, the normal 2.5e-11 degrees at most (the
// piece's net is the patch's split many times over); seen orthographically, 3.3e-15 and
// 2.4e-11. The bounds are about ten times those.
void expect_frames_from_the_screen(const Scene& scene) {
  const ScreenScene screen(scene, 512, 512);
  const PixelWindow window{0, 512, 0, 512};
  for (const SubdivisionEnd end : {SubdivisionEnd::scan, SubdivisionEnd::pixel}) {
    SCOPED_TRACE(subdivision_end_name(end));
    int framed = 0, unframed = 0, refused = 0;
    double position = 0, normal = 0;
    SubdivisionCounts counts;
    for (const ScreenPatchEntry& patch : screen.patches)
      subdivide(patch.screen, window, screen.clip(), default_visits(window), counts,
                [&](const Fragment& f) {
                  const ScannedCentre* c = f.centre();
                  if (!c) return void(++unframed);
                  ++framed;
                  if (c->frame_end != FrameEnd::given) return void(++refused);
                  const BezierPatch::Frame got{c->position, c->normal};
                  const BezierPatch::Frame want = patch.world->frame(f.u, f.v);
                  position = std::max(position, glm::length(got.position - want.position) / 3.0);
                  normal = std::max(normal, std::atan2(glm::length(glm::cross(got.normal, want.normal)),
                                                       glm::dot(got.normal, want.normal)) * 180 / std::acos(-1.0));
                },
                end);
    if (end == SubdivisionEnd::pixel) {
      EXPECT_EQ(framed, 0);
      EXPECT_GT(unframed, 50000);
      continue;
    }
    std::printf("scanned: %d framed, %d not; position %.2g of the size, normal %.2g degrees\n", framed, unframed,
                position, normal);
    EXPECT_GT(framed, 20000);
    EXPECT_LT(unframed, framed / 20);  // the leaves' centres, at folds and silhouettes
    EXPECT_EQ(refused, 0);
    EXPECT_LT(position, 3e-14);
    EXPECT_LT(normal, 2.5e-10);
  }
  DepthClip without = screen.clip();
  without.world = false;
  int tried = 0, scanned = 0;
  SubdivisionCounts counts;
  for (const ScreenPatchEntry& patch : screen.patches)
    subdivide(patch.screen, window, without, default_visits(window), counts,
              [&](const Fragment& f) {
                if (const ScannedCentre* c = f.centre()) ++scanned, tried += c->frame_end != FrameEnd::none;
              },
              SubdivisionEnd::scan);
  EXPECT_GT(scanned, 20000);
  EXPECT_EQ(tried, 0);
}

// In perspective E is W; in the orthographic projection W is 1 and the slopes of E are sums of
// their own.
TEST(DirectScan, ScannedCentresBringTheSurfacesFrameFromTheScreen) {
  Scene scene = read_scene(fixture("scenes/teapot.toml"));
  {
    SCOPED_TRACE("perspective");
    expect_frames_from_the_screen(scene);
  }
  SCOPED_TRACE("orthographic");
  scene.camera.projection = Projection::orthographic;
  scene.camera.ortho_height = 5;
  expect_frames_from_the_screen(scene);
}

// The shading takes them: with the scan the plain teapot's shading evaluates the patch only at
// the leaves' centres, the same on one thread as on two (whose shading groups fragments); the
// subdivision to pixels evaluates it at every shaded fragment.
TEST(DirectScan, TheShadingEvaluatesThePatchOnlyWhereNoFrameCameFromTheScreen) {
  Scene scene = read_scene(fixture("scenes/teapot.toml"));
  Memory memory;
  const JobResult pixel = run_job(scene, BandLayout::utah(), memory, {}, 1);
  EXPECT_EQ(pixel.stats.patch_evaluations, pixel.stats.fragments_shaded);
  scene.subdivision = SubdivisionEnd::scan;
  const JobResult one = run_job(scene, BandLayout::utah(), memory, {}, 1);
  const JobResult two = run_job(scene, BandLayout::utah(), memory, {}, 2);
  EXPECT_GT(one.stats.fragments_shaded, 20000u);
  EXPECT_LT(one.stats.patch_evaluations * 50, one.stats.fragments_shaded);
  EXPECT_GT(one.stats.patch_evaluations, 0u);  // the leaves' centres
  EXPECT_EQ(two.stats.patch_evaluations, one.stats.patch_evaluations);
  EXPECT_EQ(two.stats.shading, one.stats.shading);
  EXPECT_EQ(two.stats.fragments_shaded, one.stats.fragments_shaded);
}

// What the shading counts for a scanned centre: what its lanes computed for its frame
// (WorldFrames::ops_to its end) in place of the patch's frame where they gave it, and its
// corners' (u, v) where a texture reads them; against the same fragment as a leaf's, which
// evaluates the patch and brings its corners.
TEST(DirectScan, TheShadingCountsWhatAScannedCentresLanesComputed) {
  for (const char* name : {"scenes/teapot.toml", "scenes/fig2-grid.toml"}) {
    SCOPED_TRACE(name);
    const Scene scene = read_scene(fixture(name));
    const ScreenScene screen(scene, 512, 512);
    const FragmentShader shader(screen);
    const ScreenPatchEntry& patch = screen.patches[5];
    const bool textured = patch.object->texture != nullptr;
    const Real u = 0.4, v = 0.6;
    FloatOps frame_ops;
    const BezierPatch::Frame at = patch.world->frame(u, v, frame_ops);
    Fragment leaf{200, 150, u, v, 20, {}};
    LeafCorners& own = leaf.shape.emplace<LeafCorners>();
    own.xy = {Vec2(199.5, 149.5), Vec2(199.5, 150.5), Vec2(200.5, 149.5), Vec2(200.5, 150.5)};
    own.uv0 = Vec2(u - 0.01, v - 0.01), own.uv1 = Vec2(u + 0.01, v + 0.01);
    RenderStats as_leaf;
    shader.shade(patch, leaf, as_leaf);
    EXPECT_EQ(as_leaf.patch_evaluations, 1u);
    const FloatOps corners = textured ? Fragment::kCornerUvOps : FloatOps{};
    for (const FrameEnd end : {FrameEnd::none, FrameEnd::short_tangent, FrameEnd::degenerate, FrameEnd::given}) {
      SCOPED_TRACE(static_cast<int>(end));
      Fragment scanned = leaf;
      scanned.shape = ScannedCentre{at.position, at.normal, Vec2(50, 1), Vec2(-2, 50), end};
      RenderStats tally;
      shader.shade(patch, scanned, tally);
      if (end == FrameEnd::given) {
        EXPECT_EQ(tally.patch_evaluations, 0u);
        EXPECT_EQ(tally.shading + frame_ops, as_leaf.shading + WorldFrames::ops_to(end) + corners);
      } else {
        EXPECT_EQ(tally.patch_evaluations, 1u);
        EXPECT_EQ(tally.shading, as_leaf.shading + WorldFrames::ops_to(end) + corners);
      }
    }
  }
}

// What the map back to the world counts, by how far it went.
TEST(WorldFrames, CountWhatTheyComputedToTheirEnd) {
  EXPECT_EQ(WorldFrames::ops_to(FrameEnd::none), FloatOps{});
  EXPECT_EQ(WorldFrames::ops_to(FrameEnd::short_tangent), WorldFrames::kTangentTestOps);
  EXPECT_EQ(WorldFrames::ops_to(FrameEnd::degenerate), WorldFrames::kTangentTestOps + WorldFrames::kNormalTestOps);
  EXPECT_EQ(WorldFrames::ops_to(FrameEnd::given), WorldFrames::kOps);
}

// Through the memory, the plain teapot's words are the same either way: the depth test sees the
// same depths, the shading the same points.
TEST(DirectScan, ThePlainTeapotsPictureIsTheSame) {
  Scene scene = read_scene(fixture("scenes/teapot.toml"));
  Memory memory;
  const JobResult pixel = run_job(scene, BandLayout::utah(), memory);
  scene.subdivision = SubdivisionEnd::scan;
  const JobResult scan = run_job(scene, BandLayout::utah(), memory);
  EXPECT_EQ(scan.stats.fragments, pixel.stats.fragments);
  int depth_differs = 0, intensity_differs = 0;
  for (std::size_t i = 0; i < pixel.film.depth.size(); ++i) {
    depth_differs += pixel.film.depth[i] != scan.film.depth[i];
    intensity_differs += pixel.film.intensity[i] != scan.film.intensity[i];
  }
  EXPECT_EQ(depth_differs, 0);
  EXPECT_EQ(intensity_differs, 0);
  EXPECT_GT(scan.stats.subdivision.scanned, 1000u);
}

// In the shorter arithmetics the two ends may claim a centre on a shared edge a different number
// of times (each piece's margin is its own), but they write the same pixels: the scan opens no
// hole and covers nothing more.
TEST(DirectScan, WritesThePixelsOfTheSubdivisionToPixelsInEachArithmetic) {
  for (const Arithmetic arith : {Arithmetic::host_float, Arithmetic::fp11}) {
    SCOPED_TRACE(arithmetic_name(arith));
    Scene scene = read_scene(fixture("scenes/teapot.toml"));
    scene.arith = arith;
    Memory memory;
    const JobResult pixel = run_job(scene, BandLayout::utah(), memory);
    scene.subdivision = SubdivisionEnd::scan;
    const JobResult scan = run_job(scene, BandLayout::utah(), memory);
    int written_differs = 0, written = 0;
    for (std::size_t i = 0; i < pixel.film.depth.size(); ++i) {
      const bool a = pixel.film.depth[i] != DepthWord::max_code, b = scan.film.depth[i] != DepthWord::max_code;
      written_differs += a != b;
      written += a;
    }
    EXPECT_EQ(written_differs, 0);
    EXPECT_GT(written, 20000);
  }
}

// In another arithmetic a scanned centre's corners are computed in its numbers and come as their
// (u, v) alone (PixelCorners): on screen they are the pixel's own, exactly. A leaf's come as its
// corners on screen and its square of parameters.
TEST(DirectScan, AnotherArithmeticsScannedCentresBringTheirCornersInUVAlone) {
  const Scene scene = read_scene(fixture("scenes/teapot.toml"));
  const ScreenScene screen(scene, 512, 512);
  const PixelWindow window{0, 512, 0, 512};
  for (const Arithmetic arith : {Arithmetic::fp11, Arithmetic::fixed}) {
    SCOPED_TRACE(arithmetic_name(arith));
    int given = 0, leaves = 0, wrong = 0;
    SubdivisionCounts counts;
    Fp11Errors errors;
    for (const ScreenPatchEntry& patch : screen.patches)
      subdivide_in(
          arith, patch.screen, window, screen.clip(), default_visits(window), counts, errors,
          [&](const Fragment& f) {
            wrong += f.scanned();  // a frame from the screen only in double precision
            if (std::holds_alternative<PixelCorners>(f.shape)) {
              ++given;
              const std::array<Vec2, 4> pixel = {Vec2(f.x, f.y), Vec2(f.x, f.y + 1), Vec2(f.x + 1, f.y),
                                                 Vec2(f.x + 1, f.y + 1)};
              wrong += f.corner_xy() != pixel;
            } else if (const auto* leaf = std::get_if<LeafCorners>(&f.shape)) {
              ++leaves;
              wrong += !(leaf->uv0.x < leaf->uv1.x && leaf->uv0.y < leaf->uv1.y);
            }
          },
          SubdivisionEnd::scan);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(given, 20000);
    EXPECT_GT(leaves, 100);
  }
}

// Where a texture is filtered the footprints differ (a leaf's corners against the pixel's own
// derivatives), and so may the intensities. Measured (2026-12-15, 16-bit words of 65535): figure
// 2 differs by 24 on average, 399 of its 27,115 pixels by more than 1/255; figure 10 (texture
// and reflection) by 69, 1,513 pixels (the rim and the lid, seen at a grazing angle, where the
// affine footprint of either is a poor guess). The bounds are twice those.
TEST(DirectScan, TexturedPicturesDifferOnlyByTheFootprint) {
  struct Case {
    const char* scene;
    double mean;
    int apart;  // pixels more than 1/255 apart
  };
  for (const Case c : {Case{"fig2-grid.toml", 48, 800}, Case{"fig10-glazed.toml", 140, 3000}}) {
    SCOPED_TRACE(c.scene);
    Scene scene = read_scene(fixture(std::string("scenes/") + c.scene));
    Memory memory;
    const JobResult pixel = run_job(scene, BandLayout::utah(), memory);
    scene.subdivision = SubdivisionEnd::scan;
    const JobResult scan = run_job(scene, BandLayout::utah(), memory);
    double sum = 0;
    int covered = 0, apart = 0;
    for (std::size_t i = 0; i < pixel.film.intensity.size(); ++i) {
      if (pixel.film.depth[i] == DepthWord::max_code) continue;
      const int d = std::abs(int(pixel.film.intensity[i]) - int(scan.film.intensity[i]));
      sum += d, ++covered, apart += d > 257;
    }
    EXPECT_GT(covered, 20000);
    EXPECT_LT(sum / covered, c.mean);
    EXPECT_LT(apart, c.apart);
  }
}

}  // namespace
}  // namespace fb76
