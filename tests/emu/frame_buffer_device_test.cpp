// The frame buffer's device registers: reset values, reads and writes, auto-increment and its
// wrap, and the transfers it counts for the clock.
#include "emu/frame_buffer_device.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/frame_buffer_driver.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

struct Bench {
  Memory memory;
  FrameBufferDevice device{memory};
  Unibus bus;
  Bench() { bus.attach(device); }
};

TEST(FrameBufferDevice, TheRegisterTableIsWhatTheDeviceDoes) {
  const auto regs = frame_buffer_registers();
  ASSERT_EQ(regs.size(), 3u);
  Bench b;
  for (const RegisterInfo& r : regs) {
    EXPECT_GE(r.address, kIoPage);
    EXPECT_EQ(r.address % 2, 0u);
    EXPECT_EQ(r.width, 16);
    if (std::string(r.name) != "FBDB") {
      EXPECT_EQ(b.bus.read_word(r.address), r.reset) << r.name;  // power-up values
    }
    int bits = 0;
    for (const RegisterField& f : r.fields) bits += f.bits;
    EXPECT_LE(bits, 16) << r.name;
  }
  EXPECT_EQ(regs[0].address, kFBCS);
  EXPECT_EQ(regs[1].address, kFBWA);
  EXPECT_EQ(regs[2].address, kFBDB);
}

TEST(FrameBufferDevice, OnlyTheWritableBitsChangeAndReadyStaysSet) {
  Bench b;
  b.bus.write_word(kFBCS, 0177777);
  EXPECT_EQ(b.bus.read_word(kFBCS), kCsInc | kCsXa | kCsIe | kCsRdy);
  b.bus.write_word(kFBCS, 0);
  EXPECT_EQ(b.bus.read_word(kFBCS), kCsRdy);
  b.bus.write_word(kFBWA, 0123456);
  EXPECT_EQ(b.bus.read_word(kFBWA), 0123456);
  b.bus.write_word(kFBCS, 0177777);
  b.bus.init();
  EXPECT_EQ(b.bus.read_word(kFBCS), kCsRdy);
  EXPECT_EQ(b.bus.read_word(kFBWA), 0);
}

TEST(FrameBufferDevice, DataBufferReadsAndWritesTheAddressedWord) {
  Bench b;
  b.bus.write_word(kFBCS, 1 << kCsXaShift);  // XA = 1: words 0200000 on
  b.bus.write_word(kFBWA, 5);
  b.bus.write_word(kFBDB, 0707);
  EXPECT_EQ(b.memory.peek(0200005), 0707);
  EXPECT_EQ(b.bus.read_word(kFBDB), 0707);
  EXPECT_EQ(b.bus.read_word(kFBWA), 5);  // no auto-increment without INC
}

TEST(FrameBufferDevice, AutoIncrementCarriesIntoTheExtensionAndWraps) {
  Bench b;
  b.bus.write_word(kFBCS, kCsInc);
  b.bus.write_word(kFBWA, 0177777);
  b.bus.write_word(kFBDB, 1);  // word 0177777, then the address carries into XA
  EXPECT_EQ(b.bus.read_word(kFBWA), 0);
  EXPECT_EQ(b.bus.read_word(kFBCS), kCsInc | (1 << kCsXaShift) | kCsRdy);
  b.bus.write_word(kFBDB, 2);
  EXPECT_EQ(b.memory.peek(0177777), 1);
  EXPECT_EQ(b.memory.peek(0200000), 2);
  // The 19-bit address wraps from its last word to 0; the memory itself ends before that.
  b.bus.write_word(kFBCS, kCsInc | kCsXa);
  b.bus.write_word(kFBWA, 0177777);
  EXPECT_THROW(b.bus.read_word(kFBDB), BusTimeoutTrap);  // word 01777777 is past 256 KiB
  Memory big(1u << 19);
  FrameBufferDevice device(big);
  Unibus bus;
  bus.attach(device);
  bus.write_word(kFBCS, kCsInc | kCsXa);
  bus.write_word(kFBWA, 0177777);
  bus.write_word(kFBDB, 3);
  EXPECT_EQ(big.peek(01777777), 3);
  EXPECT_EQ(bus.read_word(kFBWA), 0);
  EXPECT_EQ(bus.read_word(kFBCS) & kCsXa, 0);
}

TEST(FrameBufferDevice, ATransferPastTheMemoryTrapsAndChangesNothing) {
  Bench b;
  b.bus.write_word(kFBCS, 2 << kCsXaShift);  // word 0400000: byte 01000000, past 256 KiB
  EXPECT_THROW(b.bus.write_word(kFBDB, 1), BusTimeoutTrap);
  for (WordIndex w = 0; w < b.memory.size_words(); w += 4099) EXPECT_EQ(b.memory.peek(w), 0);
}

// What a run of transfers leaves behind: every word, the registers, the counts.
struct Outcome {
  std::vector<std::uint16_t> words;
  std::uint16_t cs = 0, wa = 0;
  DeviceTransfers transfers;
  MemoryCounters memory;
  bool trapped = false;
  std::vector<std::uint16_t> read;
};

Outcome outcome(Bench& b, bool trapped, std::vector<std::uint16_t> read = {}) {
  Outcome o{{}, 0, 0, b.device.total_transfers(), b.memory.counters(), trapped, std::move(read)};
  for (WordIndex w = 0; w < b.memory.size_words(); ++w) o.words.push_back(b.memory.peek(w));
  o.cs = b.bus.read_word(kFBCS), o.wa = b.bus.read_word(kFBWA);
  return o;
}

void expect_same(const Outcome& run, const Outcome& cycles, const std::string& what) {
  EXPECT_EQ(run.trapped, cycles.trapped) << what;
  EXPECT_EQ(run.cs, cycles.cs) << what;
  EXPECT_EQ(run.wa, cycles.wa) << what;
  EXPECT_EQ(run.transfers.data_writes, cycles.transfers.data_writes) << what;
  EXPECT_EQ(run.transfers.data_reads, cycles.transfers.data_reads) << what;
  EXPECT_EQ(run.transfers.total(), cycles.transfers.total()) << what;
  EXPECT_EQ(run.memory.word_writes, cycles.memory.word_writes) << what;
  EXPECT_EQ(run.memory.word_reads, cycles.memory.word_reads) << what;
  EXPECT_EQ(run.read, cycles.read) << what;
  EXPECT_TRUE(run.words == cycles.words) << what << ": the memory differs";
}

// A run at FBDB (the band program's clears, spooling and display load) moves words in blocks;
// it must leave what the same transfers one cycle at a time leave: inside the memory, across
// its end (where the cycle traps), without auto-increment, and in a watched memory.
TEST(FrameBufferDevice, ARunLeavesWhatItsCyclesOneByOneLeave) {
  struct Case {
    const char* what;
    std::uint16_t cs, wa;
    std::size_t words;
    bool watched;
  };
  const Case cases[] = {
      {"inside", kCsInc, 0123, 3000, false},
      {"across XA", kCsInc, 0177000, 2000, false},
      {"across the end", kCsInc | (1 << kCsXaShift), 0177700, 0200, false},
      {"past the end", kCsInc | (2 << kCsXaShift), 0, 10, false},
      {"no increment", 0, 0456, 50, false},
      {"watched", kCsInc, 0700, 300, true},
  };
  struct Counter : BusMonitor {  // every cycle the monitor sees: write or read, address, word
    std::vector<std::array<std::uint32_t, 3>> events;
    void before_write(ByteAddress a, std::uint16_t, std::uint16_t w) override { events.push_back({0, a, w}); }
    void after_read(ByteAddress a, std::uint16_t w) override { events.push_back({1, a, w}); }
  };
  for (const Case& c : cases) {
    std::vector<std::uint16_t> words(c.words);
    for (std::size_t k = 0; k < words.size(); ++k) words[k] = static_cast<std::uint16_t>(k * 40503u + 7);
    for (const bool reading : {false, true}) {
      const std::string what = std::string(c.what) + (reading ? ", read" : ", written");
      Bench by_run, by_cycles;
      Counter run_watch, cycle_watch;
      for (Bench* b : {&by_run, &by_cycles})
        for (WordIndex w = 0; w < b->memory.size_words(); w += 3) b->memory.poke(w, static_cast<std::uint16_t>(w));
      if (c.watched) {
        by_run.memory.set_monitor(&run_watch);
        by_cycles.memory.set_monitor(&cycle_watch);
      }
      for (Bench* b : {&by_run, &by_cycles}) b->bus.write_word(kFBCS, c.cs), b->bus.write_word(kFBWA, c.wa);
      bool run_trapped = false, cycles_trapped = false;
      std::vector<std::uint16_t> run_read(reading ? c.words : 0), cycles_read;
      try {
        if (reading)
          by_run.bus.read_run(kFBDB, run_read);
        else
          by_run.bus.write_run(kFBDB, words);
      } catch (const BusTimeoutTrap&) {
        run_trapped = true;
      }
      try {
        for (const std::uint16_t w : words) {
          if (reading)
            cycles_read.push_back(by_cycles.bus.read_word(kFBDB));
          else
            by_cycles.bus.write_word(kFBDB, w);
        }
      } catch (const BusTimeoutTrap&) {
        cycles_trapped = true;
      }
      // A trapped read run leaves its words unread; compare the ones read before the trap.
      if (reading && run_trapped) run_read.resize(cycles_read.size());
      by_run.memory.set_monitor(nullptr), by_cycles.memory.set_monitor(nullptr);
      expect_same(outcome(by_run, run_trapped, run_read), outcome(by_cycles, cycles_trapped, cycles_read), what);
      EXPECT_EQ(run_watch.events, cycle_watch.events) << what;
      const bool ends_past = std::string(c.what) == "past the end" || std::string(c.what) == "across the end";
      EXPECT_EQ(run_trapped, ends_past) << what;
    }
  }
}

TEST(FrameBufferDevice, ThePixelProtocolLoadsTheAddressOnlyWhenItChanges) {
  Bench b;
  FrameBufferDriver driver(b.bus, BandLayout::utah());
  driver.read_depth(3, 1);  // FBCS, FBWA, FBDB
  driver.write_depth(3, 1, 7);  // the same word: FBDB only
  // The intensity plane lies exactly 0200000 words on: the same FBWA, another XA, so FBCS, FBDB.
  driver.write_intensity(3, 1, 9);
  const DeviceTransfers t = b.device.transfers()[0];
  EXPECT_EQ(t.status, 2u);
  EXPECT_EQ(t.address_loads, 1u);
  EXPECT_EQ(t.data_reads, 1u);
  EXPECT_EQ(t.data_writes, 2u);
  EXPECT_EQ(b.memory.peek(512 + 3), 7);
  EXPECT_EQ(b.memory.peek(65536 + 512 + 3), 9);
}

// Every band's clear and spool, and the display load, go through the device as runs.
TEST(FrameBufferDevice, TheBandProgramIsChargedForEveryBand) {
  Memory memory;
  const Scene scene = read_scene(test::fixture("scenes/teapot.toml"));
  const JobResult job = run_job(scene, BandLayout::utah(), memory);
  const auto& t = job.transfers;
  const auto use = [&t](BusUse u) { return t[static_cast<std::size_t>(u)]; };
  // A clear: two runs (depth, intensity) of 65,536 words, each one FBCS and one FBWA load.
  EXPECT_EQ(use(BusUse::clear).data_writes, 4u * 2 * 65536);
  EXPECT_EQ(use(BusUse::clear).address_loads, 4u * 2);
  EXPECT_EQ(use(BusUse::clear).data_reads, 0u);
  EXPECT_EQ(use(BusUse::spool).data_reads, 4u * 2 * 65536);
  EXPECT_EQ(use(BusUse::spool).address_loads, 4u * 2);
  EXPECT_EQ(use(BusUse::display_load).data_writes, 131072u);
  // The renderer: one FBDB read per fragment, two FBDB writes per stored one.
  EXPECT_EQ(use(BusUse::render).data_reads, job.stats.fragments);
  EXPECT_EQ(use(BusUse::render).data_writes, 2 * (job.stats.fragments - job.stats.depth_test_failures));
  // Every FBDB transfer is one word of the memory.
  std::uint64_t reads = 0, writes = 0;
  for (const DeviceTransfers& d : t) reads += d.data_reads, writes += d.data_writes;
  EXPECT_EQ(reads, memory.counters().word_reads);
  EXPECT_EQ(writes, memory.counters().word_writes);
}

}  // namespace
}  // namespace fb76
