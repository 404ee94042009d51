// The patches subdivided on several host threads (renderer/band_renderer.hpp): the machine sees
// the same bus cycles in the same order, and the picture and the counts are the same, as with
// one thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/subdivision_end.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

// An FNV-1a hash of every word read and written, in order: what it was, where, and the word.
class BusTrace : public BusMonitor {
 public:
  void before_write(ByteAddress address, std::uint16_t, std::uint16_t new_word) override { add(1, address, new_word); }
  void after_read(ByteAddress address, std::uint16_t word) override { add(0, address, word); }
  std::uint64_t hash = 14695981039346656037ull;
  std::uint64_t cycles = 0;

 private:
  void add(std::uint64_t kind, ByteAddress address, std::uint16_t word) {
    const std::uint64_t v = kind << 40 | std::uint64_t{address} << 16 | word;
    for (int k = 0; k < 6; ++k) hash = (hash ^ ((v >> (8 * k)) & 0xff)) * 1099511628211ull;
    ++cycles;
  }
};

struct TracedJob {
  BusTrace trace;
  JobResult job;
};

TracedJob traced_job(const Scene& scene, unsigned threads) {
  BusTrace trace;
  Memory memory;
  memory.set_monitor(&trace);
  JobResult job = run_job(scene, BandLayout::utah(), memory, {}, threads);
  return {trace, std::move(job)};
}

// What a render counted, the subdivision's and the shading's, one thread's against two.
void expect_the_same_counts(const RenderStats& a, const RenderStats& b) {
  EXPECT_EQ(a.subdivision.visits, b.subdivision.visits);
  EXPECT_EQ(a.subdivision.ops, b.subdivision.ops);
  EXPECT_EQ(a.subdivision.newton_iterations, b.subdivision.newton_iterations);
  EXPECT_EQ(a.visit_pool_used, b.visit_pool_used);
  EXPECT_EQ(a.fragments, b.fragments);
  EXPECT_EQ(a.depth_test_failures, b.depth_test_failures);
  EXPECT_EQ(a.fragments_shaded, b.fragments_shaded);
  EXPECT_EQ(a.patch_evaluations, b.patch_evaluations);
  EXPECT_EQ(a.shading, b.shading);
  for (const auto& [x, y] : {std::pair{&a.texture, &b.texture}, std::pair{&a.environment, &b.environment}}) {
    EXPECT_EQ(x->ops, y->ops);
    EXPECT_EQ(x->lookups, y->lookups);
    EXPECT_EQ(x->taps, y->taps);
    EXPECT_EQ(x->max_taps, y->max_taps);
    EXPECT_EQ(x->weighted, y->weighted);
  }
}

// One thread against two, and two threads against themselves in a second run: the ordered bus
// trace, the picture and every count.
void expect_same_machine(const std::string& scene_file, SubdivisionEnd end = SubdivisionEnd::pixel) {
  SCOPED_TRACE(scene_file + (end == SubdivisionEnd::scan ? ", the scan" : ""));
  Scene scene = read_scene(test::fixture("scenes/" + scene_file));
  scene.subdivision = end;
  const TracedJob one = traced_job(scene, 1), two = traced_job(scene, 2), again = traced_job(scene, 2);
  EXPECT_GT(one.trace.cycles, 1'000'000u);
  for (const TracedJob* other : {&two, &again}) {
    EXPECT_EQ(one.trace.cycles, other->trace.cycles);
    EXPECT_EQ(one.trace.hash, other->trace.hash);
    EXPECT_EQ(one.job.film.intensity, other->job.film.intensity);
    EXPECT_EQ(one.job.film.depth, other->job.film.depth);
    expect_the_same_counts(one.job.stats, other->job.stats);
    EXPECT_EQ(one.job.time.total().nominal, other->job.time.total().nominal);
  }
}

TEST(ParallelRender, PlainTeapotHasTheSameBusTraceOnTwoThreads) { expect_same_machine("teapot.toml"); }

TEST(ParallelRender, Figure10HasTheSameBusTraceOnTwoThreads) { expect_same_machine("fig10-glazed.toml"); }

// Patches that fill much of a band are shared among the threads in parts (renderer/band_renderer.cpp).
TEST(ParallelRender, TheCloseUpSharedInPartsHasTheSameBusTraceOnTwoThreads) { expect_same_machine("closeup-body.toml"); }
TEST(ParallelRender, TheMirrorSharedInPartsHasTheSameBusTraceOnTwoThreads) { expect_same_machine("fig5-anamorphic.toml"); }

// The direct scan (renderer/subdivision_end.hpp), the fast path of the benchmarks and the orbit.
TEST(ParallelRender, PlainTeapotScannedHasTheSameBusTraceOnTwoThreads) {
  expect_same_machine("teapot.toml", SubdivisionEnd::scan);
}
TEST(ParallelRender, Figure10ScannedHasTheSameBusTraceOnTwoThreads) {
  expect_same_machine("fig10-glazed.toml", SubdivisionEnd::scan);
}
TEST(ParallelRender, TheCloseUpScannedHasTheSameBusTraceOnTwoThreads) {
  expect_same_machine("closeup-body.toml", SubdivisionEnd::scan);
}

// A band's planes in host memory whose port hashes every word it reads and writes, in order.
class TracedPort : public FrameBufferPort {
 public:
  explicit TracedPort(int size) : size_(size), depth(static_cast<std::size_t>(size * size), 65535), intensity(depth.size(), 0) {}
  std::uint16_t read_depth(int x, int line) override { return add(0, x, line, depth[at(x, line)]); }
  std::uint16_t read_intensity(int x, int line) override { return add(1, x, line, intensity[at(x, line)]); }
  void write_depth(int x, int line, std::uint16_t w) override { depth[at(x, line)] = add(2, x, line, w); }
  void write_intensity(int x, int line, std::uint16_t w) override { intensity[at(x, line)] = add(3, x, line, w); }
  std::uint64_t hash = 14695981039346656037ull;

 private:
  std::size_t at(int x, int line) const { return static_cast<std::size_t>(line * size_ + x); }
  std::uint16_t add(std::uint64_t kind, int x, int line, std::uint16_t word) {
    const std::uint64_t v = kind << 48 | std::uint64_t(x) << 32 | std::uint64_t(line) << 16 | word;
    for (int k = 0; k < 7; ++k) hash = (hash ^ ((v >> (8 * k)) & 0xff)) * 1099511628211ull;
    return word;
  }
  int size_;

 public:
  std::vector<std::uint16_t> depth, intensity;
};

// Patches that reach the work bound (renderer/work_bound.hpp): one thread draws on the shared
// pool in scene order, and several threads, which subdivide ahead of it, drop the same pieces.
// `pulled` planes each with a control point pulled 10^12 away (hostile_geometry_test.cpp): each
// would take hundreds of millions of steps, so each one draws on the pool until it is spent; and
// then `last`, an ordinary patch.
Scene scene_at_the_bound(int pulled, const BezierPatch& last) {
  Camera c;
  c.eye = Vec3(0, -0.5, 1.2), c.look_at = Vec3(0, 8, 0), c.up = Vec3(0, 0, 1), c.fov_degrees = 50;
  std::vector<BezierPatch> patches;
  for (int k = 0; k < pulled; ++k) {
    BezierPatch p = test::flat_patch(Vec3(-4 + 0.5 * k, 0, 0), Vec3(8, 0, 0), Vec3(0, 32, 0));
    p.p[5].y = 1.1e12;
    patches.push_back(p);
  }
  patches.push_back(last);
  return test::scene_of(c, patches);
}

TEST(ParallelRender, TheWorkBoundDropsTheSamePiecesOnTwoThreads) {
  constexpr int kSize = 64;
  const Scene scene = scene_at_the_bound(4, test::flat_patch(Vec3(-1, 2, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)));
  const ScreenScene screen(scene, kSize, kSize);
  const BandLayout layout(kSize, kSize, kSize);
  TracedPort port_one(kSize), port_two(kSize);
  RenderStats one, two;
  render_band(screen, layout, 0, port_one, one, {}, 1);
  render_band(screen, layout, 0, port_two, two, {}, 2);
  ASSERT_GT(one.subdivision.bounded, 0u) << "the scene must reach the bound";
  EXPECT_GT(one.fragments_shaded, 0u);
  EXPECT_EQ(one.subdivision.bounded, two.subdivision.bounded);
  expect_the_same_counts(one, two);
  EXPECT_EQ(port_one.hash, port_two.hash);
  EXPECT_EQ(port_one.depth, port_two.depth);
  EXPECT_EQ(port_one.intensity, port_two.intensity);
}

// The same across bands (render_bands): with two threads the next band's patches, some of them
// in parts, are subdivided before the band before is stored, with the pool as it stood; the
// stores then give each patch the bound one thread gives it, and the same pieces are dropped.
TEST(ParallelRender, TheWorkBoundDropsTheSamePiecesAcrossBandsOnTwoThreads) {
  constexpr int kSize = 128, kBandLines = 64;
  // The last patch fills both bands.
  const Scene scene = scene_at_the_bound(3, test::flat_patch(Vec3(-3, 2, -2), Vec3(6, 0, 0), Vec3(0, 0, 4)));
  const ScreenScene screen(scene, kSize, kSize);
  const BandLayout layout(kSize, kSize, kBandLines);
  struct Run {
    TracedPort port{kSize};
    RenderStats stats;
    std::vector<std::uint16_t> bands;  // every band's planes as they were spooled
  };
  const auto run = [&](Run& r, unsigned threads) {
    const BandSteps steps{[&r](int) {
                            std::fill(r.port.depth.begin(), r.port.depth.end(), 65535);
                            std::fill(r.port.intensity.begin(), r.port.intensity.end(), 0);
                          },
                          [&r](int) {
                            r.bands.insert(r.bands.end(), r.port.depth.begin(), r.port.depth.end());
                            r.bands.insert(r.bands.end(), r.port.intensity.begin(), r.port.intensity.end());
                          }};
    render_bands(screen, layout, r.port, r.stats, {}, threads, steps);
  };
  Run one, two;
  run(one, 1);
  run(two, 2);
  ASSERT_GT(one.stats.subdivision.bounded, 0u) << "the scene must reach the bound";
  EXPECT_GT(one.stats.fragments_shaded, 0u);
  EXPECT_EQ(one.stats.patches, 2u * scene.objects.front().patches.size());
  expect_the_same_counts(one.stats, two.stats);
  EXPECT_EQ(one.stats.patches, two.stats.patches);
  EXPECT_EQ(one.stats.patches_culled, two.stats.patches_culled);
  EXPECT_EQ(one.port.hash, two.port.hash);
  EXPECT_EQ(one.bands, two.bands);
}

// With two threads the fragments that will pass their depth tests are shaded ahead, on a
// forecast of the depth plane that starts cleared and follows the stores. A port whose plane was
// not cleared, or that loses writes, makes tests go otherwise than forecast: the stores, the
// hooks and every count must still be those of one thread.
class UnfaithfulPort : public TracedPort {
 public:
  UnfaithfulPort(int size, bool preloaded, bool forgetful) : TracedPort(size), forgetful_(forgetful) {
    if (!preloaded) return;  // else every third word nearer than clear, some of them nearer than the teapot
    for (std::size_t k = 0; k < depth.size(); k += 3) depth[k] = static_cast<std::uint16_t>(k * 7919 % 65536);
  }
  void write_depth(int x, int line, std::uint16_t w) override {
    if (forgetful_ && (x + 3 * line) % 7 == 0) return;  // this word is lost
    TracedPort::write_depth(x, line, w);
  }

 private:
  bool forgetful_;
};

struct Drawn {
  RenderStats stats;
  std::vector<std::uint64_t> hooks;  // each call: the patch, or the store's pixel and words
  std::uint64_t hash;
  std::vector<std::uint16_t> depth, intensity;
};

Drawn draw_unfaithfully(const ScreenScene& screen, const BandLayout& layout, bool preloaded, bool forgetful,
                        unsigned threads) {
  UnfaithfulPort port(layout.width(), preloaded, forgetful);
  Drawn d;
  RenderHooks hooks;
  hooks.before_patch = [&](std::size_t patch) { d.hooks.push_back(patch); };
  hooks.after_store = [&](const StoredFragment& f) {
    d.hooks.push_back(std::uint64_t(f.x) << 40 | std::uint64_t(f.y) << 32 | std::uint64_t(f.depth.bits()) << 16 |
                      f.intensity.bits());
  };
  render_band(screen, layout, 0, port, d.stats, hooks, threads);
  d.hash = port.hash, d.depth = port.depth, d.intensity = port.intensity;
  return d;
}

TEST(ParallelRender, StoresThatGoOtherwiseThanForecastAreThoseOfOneThread) {
  constexpr int kSize = 128;
  const Scene scene = read_scene(test::fixture("scenes/fig10-glazed.toml"));
  const ScreenScene screen(scene, kSize, kSize);
  const BandLayout layout(kSize, kSize, kSize);
  const std::uint64_t faithful = draw_unfaithfully(screen, layout, false, false, 1).stats.fragments_shaded;
  for (const auto& [preloaded, forgetful] : {std::pair{true, false}, std::pair{false, true}}) {
    SCOPED_TRACE(preloaded ? "a plane not cleared" : "a port that loses writes");
    const Drawn one = draw_unfaithfully(screen, layout, preloaded, forgetful, 1);
    const Drawn two = draw_unfaithfully(screen, layout, preloaded, forgetful, 2);
    // Nearer words held from the start fail fragments forecast to pass; lost words pass
    // fragments forecast to fail.
    if (preloaded) {
      EXPECT_LT(one.stats.fragments_shaded, faithful);
    } else {
      EXPECT_GT(one.stats.fragments_shaded, faithful);
    }
    EXPECT_EQ(one.hash, two.hash);
    EXPECT_EQ(one.depth, two.depth);
    EXPECT_EQ(one.intensity, two.intensity);
    EXPECT_EQ(one.hooks, two.hooks);
    expect_the_same_counts(one.stats, two.stats);
  }
}

}  // namespace
}  // namespace fb76
