// The patches subdivided on several host threads (renderer/band_renderer.hpp): the machine sees
// the same bus cycles in the same order, and the picture and the counts are the same, as with
// one thread.
#include <gtest/gtest.h>

#include <cstdint>

#include "emu/band_scheduler.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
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

void expect_same_machine(const std::string& scene_file) {
  SCOPED_TRACE(scene_file);
  const Scene scene = read_scene(test::fixture("scenes/" + scene_file));
  const TracedJob one = traced_job(scene, 1), two = traced_job(scene, 2);
  EXPECT_GT(one.trace.cycles, 1'000'000u);
  EXPECT_EQ(one.trace.cycles, two.trace.cycles);
  EXPECT_EQ(one.trace.hash, two.trace.hash);
  EXPECT_EQ(one.job.film.intensity, two.job.film.intensity);
  EXPECT_EQ(one.job.film.depth, two.job.film.depth);
  const RenderStats &a = one.job.stats, &b = two.job.stats;
  EXPECT_EQ(a.subdivision.visits, b.subdivision.visits);
  EXPECT_EQ(a.subdivision.ops, b.subdivision.ops);
  EXPECT_EQ(a.subdivision.newton_iterations, b.subdivision.newton_iterations);
  EXPECT_EQ(a.visit_pool_used, b.visit_pool_used);
  EXPECT_EQ(a.fragments, b.fragments);
  EXPECT_EQ(a.fragments_shaded, b.fragments_shaded);
  EXPECT_EQ(a.shading, b.shading);
  EXPECT_EQ(a.texture.ops, b.texture.ops);
  EXPECT_EQ(a.environment.ops, b.environment.ops);
  EXPECT_EQ(one.job.time.total().nominal, two.job.time.total().nominal);
}

TEST(ParallelRender, PlainTeapotHasTheSameBusTraceOnTwoThreads) { expect_same_machine("teapot.toml"); }

TEST(ParallelRender, Figure10HasTheSameBusTraceOnTwoThreads) { expect_same_machine("fig10-glazed.toml"); }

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
TEST(ParallelRender, TheWorkBoundDropsTheSamePiecesOnTwoThreads) {
  constexpr int kSize = 64;
  Camera c;
  c.eye = Vec3(0, -0.5, 1.2), c.look_at = Vec3(0, 8, 0), c.up = Vec3(0, 0, 1), c.fov_degrees = 50;
  std::vector<BezierPatch> patches;
  for (int k = 0; k < 4; ++k) {
    // A plane with a control point pulled 10^12 away (hostile_geometry_test.cpp): it would take
    // hundreds of millions of steps, so each one draws on the pool until it is spent.
    BezierPatch p = test::flat_patch(Vec3(-4 + 0.5 * k, 0, 0), Vec3(8, 0, 0), Vec3(0, 32, 0));
    p.p[5].y = 1.1e12;
    patches.push_back(p);
  }
  patches.push_back(test::flat_patch(Vec3(-1, 2, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)));
  const Scene scene = test::scene_of(c, patches);
  const ScreenScene screen(scene, kSize, kSize);
  const BandLayout layout(kSize, kSize, kSize);
  TracedPort port_one(kSize), port_two(kSize);
  RenderStats one, two;
  render_band(screen, layout, 0, port_one, one, {}, 1);
  render_band(screen, layout, 0, port_two, two, {}, 2);
  ASSERT_GT(one.subdivision.bounded, 0u) << "the scene must reach the bound";
  EXPECT_GT(one.fragments_shaded, 0u);
  EXPECT_EQ(one.subdivision.bounded, two.subdivision.bounded);
  EXPECT_EQ(one.subdivision.visits, two.subdivision.visits);
  EXPECT_EQ(one.subdivision.ops, two.subdivision.ops);
  EXPECT_EQ(one.visit_pool_used, two.visit_pool_used);
  EXPECT_EQ(port_one.hash, port_two.hash);
  EXPECT_EQ(port_one.depth, port_two.depth);
  EXPECT_EQ(port_one.intensity, port_two.intensity);
}

}  // namespace
}  // namespace fb76
