// The emulated clock: exact, deterministic counts; each cost table entry's conversion; time
// growing with every count; and a scene whose counts are worked out by hand.
#include "emu/clock.hpp"

#include <gtest/gtest.h>

#include "emu/band_scheduler.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

JobResult render(const Scene& scene) {
  Memory memory;
  return run_job(scene, BandLayout::utah(), memory);
}

bool same(const JobCounts& a, const JobCounts& b) {
  for (std::size_t p = 0; p < kPartCount; ++p)
    if (!(a.parts[p].ops == b.parts[p].ops) || a.parts[p].events != b.parts[p].events ||
        a.parts[p].bus_cycles != b.parts[p].bus_cycles)
      return false;
  return true;
}

TEST(Clock, CountsAreTheSameInEveryRun) {
  const Scene scene = read_scene(test::fixture("scenes/fig10-glazed.toml"));
  const JobResult a = render(scene), b = render(scene);
  EXPECT_TRUE(same(job_counts(a.stats, a.transfers), job_counts(b.stats, b.transfers)));
  EXPECT_EQ(a.time.total().nominal, b.time.total().nominal);
  EXPECT_GT(a.time[Part::texture].nominal, 0);
  EXPECT_GT(a.time[Part::reflection].nominal, 0);
}

// One count of one kind costs exactly its table entry, in each column.
TEST(Clock, EachEntryConvertsAsTheTableSays) {
  const std::pair<std::uint64_t FloatOps::*, Cost> fp[] = {
      {&FloatOps::add, Cost::fp_add},   {&FloatOps::mul, Cost::fp_mul},   {&FloatOps::div, Cost::fp_div},
      {&FloatOps::sqrt, Cost::fp_sqrt}, {&FloatOps::trig, Cost::fp_trig}, {&FloatOps::power, Cost::fp_power}};
  for (const auto& [field, c] : fp) {
    JobCounts j;
    j[Part::shading].ops.*field = 1;
    const Span t = emulated_time(j).total();
    EXPECT_DOUBLE_EQ(t.nominal, cost(c).nominal * 1e-6) << cost(c).name;
    EXPECT_DOUBLE_EQ(t.low, cost(c).low * 1e-6);
    EXPECT_DOUBLE_EQ(t.high, cost(c).high * 1e-6);
  }
  for (const CostEntry& e : cost_table()) {
    if (std::string(e.unit) != "instructions") continue;
    JobCounts j;
    j[Part::subdivision][e.cost] = 1;
    const Span t = emulated_time(j).total();
    EXPECT_DOUBLE_EQ(t.nominal, e.nominal * cost(Cost::instruction).nominal * 1e-6) << e.name;
    EXPECT_DOUBLE_EQ(t.high, e.high * cost(Cost::instruction).high * 1e-6) << e.name;
  }
  JobCounts j;
  j[Part::clears].bus_cycles = 1;
  EXPECT_DOUBLE_EQ(emulated_time(j).total().nominal, cost(Cost::unibus_cycle).nominal * 1e-6);
}

TEST(Clock, TimeGrowsStrictlyWithEveryCount) {
  const Scene scene = read_scene(test::fixture("scenes/teapot.toml"));
  const JobResult job = render(scene);
  const JobCounts base = job_counts(job.stats, job.transfers);
  const double t0 = emulated_time(base).total().nominal;
  for (std::size_t p = 0; p < kPartCount; ++p) {
    for (std::uint64_t FloatOps::*field : {&FloatOps::add, &FloatOps::mul, &FloatOps::div, &FloatOps::sqrt,
                                           &FloatOps::trig, &FloatOps::power}) {
      JobCounts more = base;
      ++(more.parts[p].ops.*field);
      EXPECT_GT(emulated_time(more).total().nominal, t0);
    }
    for (std::size_t e = 0; e < kCostCount; ++e) {
      if (std::string(cost_table()[e].unit) != "instructions") continue;
      JobCounts more = base;
      ++more.parts[p].events[e];
      EXPECT_GT(emulated_time(more).total().nominal, t0);
    }
    JobCounts more = base;
    ++more.parts[p].bus_cycles;
    EXPECT_GT(emulated_time(more).total().nominal, t0);
  }
}

// Clears and spooling are charged for every band: two runs of 65,536 words, each with its FBCS
// and FBWA loads, the words' cycles and their loop instructions.
TEST(Clock, BandClearsAndSpoolingAreChargedForEveryBand) {
  const JobResult job = render(read_scene(test::fixture("scenes/teapot.toml")));
  const JobCounts j = job_counts(job.stats, job.transfers);
  for (const Part part : {Part::clears, Part::spooling}) {
    EXPECT_EQ(j[part].bus_cycles, 4u * 2 * (65536 + 2));
    EXPECT_EQ(j[part][Cost::run_instructions], 4u * 2 * 65536);
    const double expected = 1e-6 * (4.0 * 2 * (65536 + 2) * (cost(Cost::unibus_cycle).nominal +
                                                             cost(Cost::instruction).nominal) +
                                    4.0 * 2 * 65536 * cost(Cost::instruction).nominal);
    EXPECT_NEAR(job.time[part].nominal, expected, 1e-9);
  }
  EXPECT_EQ(j[Part::display_load].bus_cycles, 131072u + 2);
}

// An 8x8-pixel square, flat, orthographic, its corners at a quarter pixel, so that subdivision
// runs (8, 8) -> (4, 8) -> (4, 4) -> (2, 4) -> (2, 2) -> (1, 2) -> (1, 1) -> (0.5, 1) -> (0.5, 0.5)
// pixels (the longer side split, u first on a tie): 1 + 2 + ... + 64 pieces hold a centre and are
// split; of the 128 half-pixel-wide pieces half hold none (culled), and of the 128 quarter-pixel
// leaves' candidates half again. Each leaf has one centre exactly at its middle, where Newton
// starts: one iteration. Every fragment is stored.
TEST(Clock, AFlatSquareCostsWhatIsWorkedOutByHand) {
  const BezierPatch square = test::flat_patch(Vec3(100.25, 100.25, 0), Vec3(8, 0, 0), Vec3(0, 8, 0));
  const JobResult job = render(test::scene_of(test::pixel_camera(), {square}));
  const RenderStats& s = job.stats;
  EXPECT_EQ(s.patches, 1u);
  EXPECT_EQ(s.patches_culled, 3u);  // the other bands
  EXPECT_EQ(s.subdivision.visits, 383u);
  EXPECT_EQ(s.subdivision.splits, 191u);
  EXPECT_EQ(s.subdivision.culled, 128u);
  EXPECT_EQ(s.subdivision.leaves, 64u);
  EXPECT_EQ(s.subdivision.newton_iterations, 64u);
  EXPECT_EQ(s.subdivision.net_evaluations, 64u);
  EXPECT_EQ(s.fragments, 64u);
  EXPECT_EQ(s.depth_test_failures, 0u);
  EXPECT_EQ(s.fragments_shaded, 64u);
  EXPECT_EQ(s.patch_evaluations, 64u);
  // Subdivision, per piece: its bounds (16 points, 2 div and 4 compares) and the window test
  // (10 compares): 74 add, 32 div; per piece not culled: the depth range and the leaf test, 38
  // add; per split: the axis (97 add) and the split (97 add, 97 mul); per leaf: its centre
  // range (8), the fold test (28 add, 8 mul), one evaluation of the net (198 add, 284 mul), the
  // residual (5 add, 2 mul, 1 div), the tests after it with the edge margins (13 add, 2 div), the
  // answer's clip test and the choice of the nearest (3 add) and the fragment (2 add, 2 mul).
  const FloatOps sub = s.subdivision.ops;
  EXPECT_EQ(sub.add, 383u * 74 + 255u * 38 + 191u * 194 + 64u * (8 + 28 + 198 + 5 + 13 + 3 + 2));
  EXPECT_EQ(sub.mul, 191u * 97 + 64u * (8 + 284 + 2 + 2));
  EXPECT_EQ(sub.div, 383u * 32 + 64u * (1 + 2));
  EXPECT_EQ(sub.sqrt + sub.trig + sub.power, 0u);
  // Shading, per fragment: its depth word (6 add, 2 mul, 1 div); the patch's point and normal
  // (an evaluation: the two bases, 6 add and 44 mul; along v, four rows' points and
  // derivatives, 72 add and 96 mul; along u, the point and two derivatives, 27 add and 36 mul;
  // then the cross product, three lengths, the test and the division: 11 add, 17 mul, 3 div,
  // 3 sqrt); the normal turned to the viewer (3 add, 3 mul); Lambert, the gloss test and the sum
  // (7 add, 6 mul); the intensity word (4 add, 1 mul).
  EXPECT_EQ(s.shading.add, 64u * (6 + (6 + 72 + 27) + 11 + 3 + 7 + 4));
  EXPECT_EQ(s.shading.mul, 64u * (2 + (44 + 96 + 36) + 17 + 3 + 6 + 1));
  EXPECT_EQ(s.shading.div, 64u * (1 + 3));
  EXPECT_EQ(s.shading.sqrt, 64u * 3);
  // The device: per fragment FBCS and FBWA for the depth word, its read and write, FBCS again
  // and the intensity write (the intensity plane lies 0200000 words on: the same FBWA).
  const DeviceTransfers& render_bus = job.transfers[static_cast<std::size_t>(BusUse::render)];
  EXPECT_EQ(render_bus.status, 128u);
  EXPECT_EQ(render_bus.address_loads, 64u);
  EXPECT_EQ(render_bus.data_reads, 64u);
  EXPECT_EQ(render_bus.data_writes, 128u);
}

TEST(Clock, DurationsReadAsPeopleWriteThem) {
  EXPECT_EQ(format_duration(0.0123), "12.3 ms");
  EXPECT_EQ(format_duration(12.34), "12.3 s");
  EXPECT_EQ(format_duration(25 * 60 + 7.9), "25 min 07 s");
  EXPECT_EQ(format_duration(3 * 3600 + 125), "3 h 02 min");
}

}  // namespace
}  // namespace fb76
