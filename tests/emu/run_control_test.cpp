// The run control with a real render thread: pausing, stepping, watchpoints, breaks at an
// emulated time, pacing (against fake clocks) and stopping.
#include "emu/run_control.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "emu/address_map.hpp"
#include "emu/band_scheduler.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"
#include "support/write_recorder.hpp"

namespace fb76 {
namespace {

// A render on its own thread whose memory is watched by a RunControl.
class ControlledRender {
 public:
  explicit ControlledRender(const std::function<void(RunControl&)>& before_start = {}, bool fake_clock = false) {
    memory_.set_monitor(&control_);
    if (fake_clock) control_.set_clock(microsecond_a_write());
    if (before_start) before_start(control_);
    worker_ = std::thread([this] {
      JobHooks hooks;
      hooks.before_band = [this](int band) { control_.before_band(band); };
      hooks.render.before_patch = [this](std::size_t patch) { control_.before_patch(patch); };
      try {
        run_job(scene(), BandLayout::utah(), memory_, hooks);
        control_.finish(RunState::finished);
      } catch (const RenderStopped&) {
        control_.finish(RunState::stopped);
      }
    });
  }
  ~ControlledRender() {
    control_.stop();
    worker_.join();
  }

  static const Scene& scene() {
    static const Scene s = read_scene(test::fixture("scenes/teapot.toml"));
    return s;
  }

  // Waits (bounded) until the machine is in the given state.
  bool wait_for(RunState state) {
    return wait_until([state](const RunControl::Snapshot& s) { return s.state == state; });
  }
  // Waits (bounded) until the render thread is held at a halt: the memory holds still.
  bool wait_for_halt() {
    return wait_until([](const RunControl::Snapshot& s) { return s.state == RunState::paused && s.halted; });
  }
  bool wait_until(const std::function<bool(const RunControl::Snapshot&)>& condition) {
    for (int k = 0; k < 20000; ++k) {
      if (condition(control_.snapshot())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }

  // An emulated clock for the tests: each word write done costs one microsecond.
  std::function<double()> microsecond_a_write() {
    return [this] { return static_cast<double>(memory_.counters().word_writes) * 1e-6; };
  }

  RunControl& control() { return control_; }
  Memory& memory() { return memory_; }

 private:
  Memory memory_;
  RunControl control_;
  std::thread worker_;
};

TEST(RunControl, PausesBeforeTheChosenWriteAndStepsExactly) {
  ControlledRender r([](RunControl& c) { c.pause_at_write(1000); });
  ASSERT_TRUE(r.wait_for(RunState::paused));
  EXPECT_EQ(r.memory().counters().word_writes, 1000u);
  EXPECT_EQ(r.control().snapshot().writes, 1000u);
  r.control().step_writes(37);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(r.wait_for(RunState::paused));
  EXPECT_EQ(r.memory().counters().word_writes, 1037u);
}

// While nothing needs the words one by one, the band program's runs (clears, spooling, display
// load) go whole (RunControl::takes_runs); a pause that is never reached keeps the run control's
// attention, so every word goes by itself. Either way the render ends with the same memory, the
// same count of writes and the same last writes.
TEST(RunControl, RunsGoWholeAndEndAsWordByWord) {
  ControlledRender whole;
  ControlledRender by_word([](RunControl& c) { c.pause_at_write(1'000'000'000); });
  ASSERT_TRUE(whole.wait_for(RunState::finished));
  ASSERT_TRUE(by_word.wait_for(RunState::finished));
  EXPECT_TRUE(whole.control().takes_runs());
  EXPECT_FALSE(by_word.control().takes_runs());
  const RunControl::Snapshot a = whole.control().snapshot(), b = by_word.control().snapshot();
  EXPECT_GT(a.writes, 700'000u);  // the plain teapot's 719,970
  EXPECT_EQ(a.writes, b.writes);
  EXPECT_EQ(a.writes, whole.memory().counters().word_writes);
  ASSERT_EQ(a.recent_count, RunControl::kRecentWrites);
  EXPECT_EQ(a.recent, b.recent);
  EXPECT_EQ(whole.memory().counters().word_reads, by_word.memory().counters().word_reads);
  int differ = 0;
  for (WordIndex w = 0; w < whole.memory().size_words(); ++w) differ += whole.memory().peek(w) != by_word.memory().peek(w);
  EXPECT_EQ(differ, 0);
}

TEST(RunControl, RecordsTheLastWritesNewestFirst) {
  ControlledRender r([](RunControl& c) { c.pause_at_write(10); });
  ASSERT_TRUE(r.wait_for(RunState::paused));
  const RunControl::Snapshot s = r.control().snapshot();
  ASSERT_EQ(s.recent_count, 10u);
  // The first writes clear band 0's depth plane as one run: words 0, 1, 2 ...
  EXPECT_EQ(s.recent[0], 2u * 9);
  EXPECT_EQ(s.recent[1], 2u * 8);
  EXPECT_EQ(s.recent[9], 0u);
  EXPECT_EQ(s.band, 0);
}

TEST(RunControl, StepsOnePatchAtATime) {
  ControlledRender r([](RunControl& c) { c.pause(); });
  ASSERT_TRUE(r.wait_for(RunState::paused));
  EXPECT_EQ(r.control().snapshot().writes, 0u);  // paused before the first write
  r.control().step_patch();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(r.wait_for(RunState::paused));
  const RunControl::Snapshot first = r.control().snapshot();
  EXPECT_EQ(first.band, 1);  // band 0 holds no part of the teapot: all its patches are culled
  EXPECT_GE(first.patch, 0);
  EXPECT_EQ(first.writes, 2u * 2 * 65536);  // the clearing of bands 0 and 1 and nothing else
  r.control().step_patch();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(r.wait_for(RunState::paused));
  const RunControl::Snapshot second = r.control().snapshot();
  EXPECT_TRUE(second.band > first.band || second.patch > first.patch);
}

TEST(RunControl, StopEndsTheRenderWithNothingHalfWritten) {
  ControlledRender r([](RunControl& c) { c.pause_at_write(5000); });
  ASSERT_TRUE(r.wait_for(RunState::paused));
  r.control().stop();
  ASSERT_TRUE(r.wait_for(RunState::stopped));
  EXPECT_EQ(r.memory().counters().word_writes, 5000u);  // the write it was waiting at never happened
}

TEST(RunControl, ResumedRenderFinishesWithThePictureOfAnUncontrolledOne) {
  ControlledRender r([](RunControl& c) { c.pause_at_write(20000); });
  ASSERT_TRUE(r.wait_for(RunState::paused));
  r.control().resume();
  ASSERT_TRUE(r.wait_for(RunState::finished));
  Memory plain;
  run_job(ControlledRender::scene(), BandLayout::utah(), plain);
  for (WordIndex i = 0; i < plain.size_words(); ++i) ASSERT_EQ(r.memory().peek(i), plain.peek(i));
}

// The pace is an upper bound on the writes in any stretch of time. Real time is a fake clock
// that only the test moves, in uneven steps, so the bound is checked exactly, whatever the
// host's speed or load: a write goes while the machine is less than one write ahead of R t, so
// after t seconds at R writes a second the render is held with ceil(R t + 1) writes done.
TEST(RunControl, PaceBoundsTheWriteRate) {
  constexpr double kRate = 20000;
  std::atomic<double> real{0};
  ControlledRender r([&](RunControl& c) {
    c.set_time_source([&real] { return real.load(); });
    c.set_writes_per_second(kRate);
  });
  const auto held_at = [&](std::uint64_t writes) {
    return r.wait_until([writes](const RunControl::Snapshot& s) { return s.held_by_pace && s.writes == writes; });
  };
  ASSERT_TRUE(held_at(1));  // the pace's origin is real time 0, at the first write
  // R t = 2.26, 9.66, 49.66, 49.91, 249.91, 311.91: never near a whole number of writes.
  const double steps[] = {0.000113, 0.00037, 0.002, 0.0000125, 0.01, 0.0031};
  double t = 0;
  for (const double step : steps) {
    t += step;
    real = t;
    const auto bound = static_cast<std::uint64_t>(std::ceil(kRate * t + 1));
    EXPECT_TRUE(held_at(bound)) << "at " << t << " s: " << r.control().snapshot().writes << " writes, expected " << bound;
    EXPECT_LT(static_cast<double>(r.control().snapshot().writes), kRate * t + 2);
  }
}

// pause() returns only when no further bus cycle can happen: the render thread is held at a
// halt, and the memory's own count of writes stands still at the run control's. Many times,
// at whatever moment the render thread is in (a write let through, between writes, paced).
TEST(RunControl, PauseReturnsWithTheRenderThreadHalted) {
  ControlledRender r;
  // Once the render thread has met the run control (before, a pause returns at once: no write
  // can have been let through, and the first one halts).
  ASSERT_TRUE(r.wait_until([](const RunControl::Snapshot& s) { return s.writes > 0; }));
  for (int k = 0; k < 200; ++k) {
    if (k == 100) r.control().set_writes_per_second(200000);  // the render thread also waits in the pace
    r.control().pause();
    const RunControl::Snapshot s = r.control().snapshot();
    if (s.state == RunState::finished) break;
    ASSERT_EQ(s.state, RunState::paused);
    ASSERT_TRUE(s.halted) << "pause() returned before the render thread halted, at round " << k;
    // The thread is held: its writes are visible here (the lock orders them) and no more come.
    ASSERT_EQ(r.memory().counters().word_writes, s.writes);
    ASSERT_EQ(r.control().snapshot().writes, s.writes);
    r.control().resume();
  }
}

// A pause before the render thread has met the run control returns at once; its first write halts.
TEST(RunControl, PauseBeforeTheRenderStartsHaltsAtTheFirstWrite) {
  ControlledRender r([](RunControl& c) { c.pause(); });
  ASSERT_TRUE(r.wait_for_halt());
  EXPECT_EQ(r.memory().counters().word_writes, 0u);
}

// A reload renders again with the same control: running from write 0, watches kept.
TEST(RunControl, RestartsForANewRender) {
  RunControl c;
  const int id = c.watch_writes(0400);
  c.finish(RunState::finished);
  c.restart();
  const RunControl::Snapshot s = c.snapshot();
  EXPECT_EQ(s.state, RunState::running);
  EXPECT_EQ(s.writes, 0u);
  EXPECT_EQ(s.band, -1);
  ASSERT_EQ(s.watches.size(), 1u);
  EXPECT_EQ(s.watches[0].id, id);
}

// Every write of an uncontrolled render of the same scene, to say where a watch must stop.
const test::WriteRecorder& uncontrolled() {
  static const test::WriteRecorder recorder = test::record_job(ControlledRender::scene(), BandLayout::utah());
  return recorder;
}

constexpr std::uint64_t kBandsZeroAndOneCleared = 2u * 2 * 65536;

const AddressRange& plane(Region region) {
  return address_map(BandLayout::utah(), MemoryContents::planes).range(region);
}

// The intensity word of the first pixel the teapot draws in band 1, and its depth word.
ByteAddress teapot_intensity_word() {
  const test::WriteRecorder& r = uncontrolled();
  for (std::uint64_t i = kBandsZeroAndOneCleared; i < r.writes.size(); ++i)
    if (plane(Region::intensity_plane).contains(r.writes[i].address) && r.writes[i].new_word != 0)
      return r.writes[i].address;
  ADD_FAILURE() << "the teapot draws nothing in band 1";
  return 0;
}

ByteAddress depth_twin(ByteAddress intensity_word) {
  return plane(Region::depth_plane).first + (intensity_word - plane(Region::intensity_plane).first);
}

// The first write to a depth word is band 0's clear: 177777 over the power-on 0.
TEST(RunControl, WatchOnAnAddressStopsBeforeTheFirstWriteToIt) {
  const ByteAddress a = depth_twin(teapot_intensity_word());
  const std::uint64_t first = *uncontrolled().first_write(a);
  ControlledRender r([a](RunControl& c) { c.watch_writes(a); });
  ASSERT_TRUE(r.wait_for_halt());
  const RunControl::Snapshot s = r.control().snapshot();
  EXPECT_EQ(s.writes, first);
  EXPECT_EQ(r.memory().counters().word_writes, first);
  EXPECT_EQ(s.stop.kind, Stop::Kind::watch);
  EXPECT_TRUE(s.stop.at_write);
  EXPECT_EQ(s.stop.address, a);
  EXPECT_EQ(s.stop.old_word, 0);
  EXPECT_EQ(s.stop.new_word, 0xFFFF);
  EXPECT_EQ(r.memory().peek(a / 2), 0) << "the held write must not have landed";
  r.control().step_writes(1);
  ASSERT_TRUE(r.wait_until([&](const RunControl::Snapshot& n) { return n.halted && n.writes == first + 1; }));
  EXPECT_EQ(r.memory().peek(a / 2), 0xFFFF);
}

// Set while paused after band 1's clear, a watch stops at the teapot's first write there; on
// resume the held write lands and the watch stops at the next write to the word.
TEST(RunControl, WatchSetWhilePausedStopsAtTheNextWriteToTheWord) {
  const ByteAddress a = teapot_intensity_word();
  const test::WriteRecorder& u = uncontrolled();
  const std::uint64_t first = *u.first_write(a, kBandsZeroAndOneCleared);
  const std::uint64_t second = *u.first_write(a, first + 1);
  ControlledRender r([](RunControl& c) { c.pause_at_write(kBandsZeroAndOneCleared); });
  ASSERT_TRUE(r.wait_for_halt());
  const int id = r.control().watch_writes(a);
  r.control().resume();
  ASSERT_TRUE(r.wait_until([&](const RunControl::Snapshot& s) { return s.halted && s.stop.sequence == 2; }));
  RunControl::Snapshot s = r.control().snapshot();
  EXPECT_EQ(s.writes, first);
  EXPECT_EQ(s.stop.new_word, u.writes[first].new_word);
  EXPECT_EQ(r.memory().peek(a / 2), 0) << "the cleared word, not yet the teapot's";
  r.control().resume();
  ASSERT_TRUE(r.wait_until([&](const RunControl::Snapshot& n) { return n.halted && n.stop.sequence == 3; }));
  s = r.control().snapshot();
  EXPECT_EQ(s.writes, second);
  EXPECT_EQ(r.memory().peek(a / 2), u.writes[first].new_word);
  r.control().clear_watch(id);
  r.control().resume();
  ASSERT_TRUE(r.wait_for(RunState::finished));
}

// The intensity plane is 0 at power-on and cleared to 0: the clears of bands 0 and 1 store the
// word it holds, so a change watch first stops at the teapot.
TEST(RunControl, WatchOnARangeIgnoresWritesThatStoreTheSameWord) {
  const ByteAddress a = teapot_intensity_word();
  const ByteAddress first = a - 020, last = a + 020;
  const test::WriteRecorder& u = uncontrolled();
  std::uint64_t change = 0, same = 0;
  for (; change < u.writes.size(); ++change) {
    const test::RecordedWrite& w = u.writes[change];
    if (w.address < first || w.address > last) continue;
    if (w.old_word != w.new_word) break;
    ++same;
  }
  ASSERT_GT(same, 0u);
  ControlledRender r([&](RunControl& c) { c.watch_changes(first, last); });
  ASSERT_TRUE(r.wait_for_halt());
  const RunControl::Snapshot s = r.control().snapshot();
  EXPECT_EQ(s.writes, change);
  EXPECT_EQ(s.stop.kind, Stop::Kind::watch);
  EXPECT_EQ(s.stop.watch.kind, Watch::Kind::change);
  EXPECT_EQ(s.stop.address, u.writes[change].address);
  EXPECT_NE(s.stop.old_word, s.stop.new_word);
  EXPECT_GE(s.band, 1);
}

TEST(RunControl, SnapshotCarriesTheEmulatedTimeWhenAClockIsSet) {
  {
    ControlledRender r([](RunControl& c) { c.pause_at_write(1000); });
    ASSERT_TRUE(r.wait_for_halt());
    EXPECT_FALSE(r.control().snapshot().emulated_seconds);
  }
  ControlledRender r([](RunControl& c) { c.pause_at_write(1000); }, true);
  ASSERT_TRUE(r.wait_for_halt());
  const RunControl::Snapshot s = r.control().snapshot();
  ASSERT_TRUE(s.emulated_seconds);
  EXPECT_DOUBLE_EQ(*s.emulated_seconds, 1000 * 1e-6);
  EXPECT_DOUBLE_EQ(*s.stop.emulated_seconds, 1000 * 1e-6);
}

// Once: after the break the machine runs on to the end.
TEST(RunControl, BreaksOnceAtAnEmulatedTime) {
  ControlledRender r([](RunControl& c) { c.break_at_time(0.0015005); }, true);
  ASSERT_TRUE(r.wait_for_halt());
  const RunControl::Snapshot s = r.control().snapshot();
  EXPECT_EQ(s.writes, 1501u);  // the first write at which 1 us a write reaches the break
  EXPECT_EQ(s.stop.kind, Stop::Kind::time);
  EXPECT_DOUBLE_EQ(s.stop.break_seconds, 0.0015005);
  EXPECT_FALSE(s.break_seconds);
  r.control().resume();
  ASSERT_TRUE(r.wait_for(RunState::finished));
}

TEST(RunControl, RefusesA1976PaceOrATimeBreakWithoutAClock) {
  RunControl c;
  EXPECT_THROW(c.set_pace_1976(10), std::logic_error);
  EXPECT_THROW(c.break_at_time(1), std::logic_error);
  c.set_clock([] { return 0.0; });
  EXPECT_THROW(c.set_pace_1976(7), std::invalid_argument);
  c.set_pace_1976(1000);
  EXPECT_EQ(c.snapshot().pace_1976, 1000);
  c.set_writes_per_second(5);  // one pace at a time
  EXPECT_EQ(c.snapshot().pace_1976, 0);
}

// Real time moves only when the test moves it, so each hold is exact: at 1 us a write and N
// times the 1976 pace, 1.0005 ms of emulated time (1001 writes) may pass per 1.0005/N ms.
TEST(RunControl, Paces1976TimeAgainstAFakeRealClock) {
  for (const int times : RunControl::kPaces1976) {
    std::atomic<double> real{0};
    ControlledRender r([&](RunControl& c) {
      c.set_time_source([&real] { return real.load(); });
      c.set_pace_1976(times);
    }, true);
    const auto held_at = [&](std::uint64_t writes) {
      return r.wait_until([writes](const RunControl::Snapshot& s) { return s.held_by_pace && s.writes == writes; });
    };
    EXPECT_TRUE(held_at(1)) << times;  // the first write costs nothing yet
    real = 1.0005e-3 / times;
    EXPECT_TRUE(held_at(1001)) << times;
    real = 2 * 1.0005e-3 / times;
    EXPECT_TRUE(held_at(2002)) << times;
    EXPECT_EQ(r.control().snapshot().pace_1976, times);
  }
}

TEST(RunControl, PacesWritesAgainstAFakeRealClock) {
  std::atomic<double> real{0};
  ControlledRender r([&](RunControl& c) {
    c.set_time_source([&real] { return real.load(); });
    c.set_writes_per_second(1000);
  });
  const auto held_at = [&](std::uint64_t writes) {
    return r.wait_until([writes](const RunControl::Snapshot& s) { return s.held_by_pace && s.writes == writes; });
  };
  EXPECT_TRUE(held_at(1));
  real = 0.0105;  // 10.5 writes' worth: a write goes while less than one write ahead
  EXPECT_TRUE(held_at(12));
}

TEST(RunControl, NamesAPauseFromTheViewer) {
  ControlledRender r([](RunControl& c) { c.pause(); });
  ASSERT_TRUE(r.wait_for_halt());
  const RunControl::Snapshot s = r.control().snapshot();
  EXPECT_EQ(s.stop.kind, Stop::Kind::viewer);
  EXPECT_EQ(s.stop.sequence, 1u);
  EXPECT_EQ(s.stop.writes, 0u);
}

}  // namespace
}  // namespace fb76
