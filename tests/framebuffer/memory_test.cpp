// The memory's bus: addressing, byte lanes, traps and counters (docs/memory-and-bands.md).
#include "framebuffer/memory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <initializer_list>
#include <optional>
#include <span>
#include <thread>
#include <vector>

namespace fb76 {
namespace {

TEST(Memory, HoldsExactly256KiBOfWords) {
  Memory m;
  EXPECT_EQ(m.size_words(), 131072u);
  EXPECT_EQ(m.size_bytes(), 262144u);
  m.write_word(0777776, 0123456);  // the last word of the 18-bit space
  EXPECT_EQ(m.read_word(0777776), 0123456);
}

TEST(Memory, ByteOrderIsThePdp11s) {
  Memory m;
  m.write_word(01000, 0xBEEF);
  EXPECT_EQ(m.read_byte(01000), 0xEF);  // low byte at the even address
  EXPECT_EQ(m.read_byte(01001), 0xBE);
  m.write_byte(01001, 0x12);
  EXPECT_EQ(m.read_word(01000), 0x12EF);
  m.write_byte(01000, 0x34);
  EXPECT_EQ(m.read_word(01000), 0x1234);
}

TEST(Memory, LaneMaskWritesOnlyItsBits) {
  Memory m;
  m.write_word(2, 0xAAAA);
  m.write_word(2, 0x5555, 0x00FF);
  EXPECT_EQ(m.read_word(2), 0xAA55);
  m.write_word(2, 0x1234, 0xFF00);
  EXPECT_EQ(m.read_word(2), 0x1255);
  m.write_word(2, 0xFFFF, 0);
  EXPECT_EQ(m.read_word(2), 0x1255);
}

// A monitor that deposits a word while it holds a write back, as the viewer does while paused.
class DepositingMonitor : public BusMonitor {
 public:
  explicit DepositingMonitor(Memory& m) : memory(m) {}
  void before_write(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word) override {
    seen_address = address, seen_old = old_word, seen_new = new_word;
    if (deposit) memory.poke(address / 2, *deposit);
  }
  Memory& memory;
  std::optional<std::uint16_t> deposit;
  ByteAddress seen_address = 0;
  std::uint16_t seen_old = 0, seen_new = 0;
};

TEST(Memory, MonitorSeesTheWordHeldAndTheWordToBeStored) {
  Memory m;
  DepositingMonitor monitor(m);
  m.write_word(0100, 0xAAAA);
  m.set_monitor(&monitor);
  m.write_byte(0101, 0x12);
  EXPECT_EQ(monitor.seen_address, 0100u);
  EXPECT_EQ(monitor.seen_old, 0xAAAA);
  EXPECT_EQ(monitor.seen_new, 0x12AA);
}

// A byte write held back while a word is deposited changes only its own byte of the deposit.
TEST(Memory, DepositWhileAWriteIsHeldIsKeptOutsideItsLanes) {
  Memory m;
  DepositingMonitor monitor(m);
  m.set_monitor(&monitor);
  monitor.deposit = 0x3456;
  m.write_byte(0200, 0x78);
  EXPECT_EQ(m.peek(0200 / 2), 0x3478);
}

TEST(Memory, OddAddressTrapsAndLeavesMemoryUnchanged) {
  Memory m;
  m.write_word(0776, 0x1111);
  m.write_word(01000, 0x2222);
  const MemoryCounters before = m.counters();
  try {
    m.write_word(0777, 0xFFFF);
    FAIL() << "no trap";
  } catch (const OddAddressTrap& trap) {
    EXPECT_EQ(trap.address(), 0777u);
    EXPECT_STREQ(trap.what(), "odd-address trap: word access at byte address 0777");
  }
  EXPECT_THROW(m.read_word(0777), OddAddressTrap);
  EXPECT_EQ(m.peek(0776 / 2), 0x1111);
  EXPECT_EQ(m.peek(01000 / 2), 0x2222);
  EXPECT_EQ(m.counters().word_writes, before.word_writes);  // a trapped cycle is not counted
  EXPECT_EQ(m.counters().word_reads, before.word_reads);
}

TEST(Memory, NonExistentAddressTimesOutAndLeavesMemoryUnchanged) {
  Memory m;
  for (std::size_t i = 0; i < m.size_words(); ++i) m.poke(static_cast<WordIndex>(i), 0x5A5A);
  try {
    m.write_word(01000000, 0);
    FAIL() << "no trap";
  } catch (const BusTimeoutTrap& trap) {
    EXPECT_EQ(trap.address(), 01000000u);
    EXPECT_STREQ(trap.what(), "bus-timeout trap: no memory at byte address 01000000");
  }
  EXPECT_THROW(m.read_word(01000002), BusTimeoutTrap);
  EXPECT_THROW(m.write_byte(01000001, 0), BusTimeoutTrap);
  EXPECT_THROW(m.write_word(01000001, 0), OddAddressTrap);  // alignment is checked first
  for (std::size_t i = 0; i < m.size_words(); ++i) ASSERT_EQ(m.peek(static_cast<WordIndex>(i)), 0x5A5A);
}

TEST(Memory, BytesAtOddAddressesAreLegal) {
  Memory m;
  EXPECT_NO_THROW(m.write_byte(0777777, 0x80));
  EXPECT_EQ(m.read_byte(0777777), 0x80);
}

TEST(Memory, CountsEveryWordCycleIncludingByteCycles) {
  Memory m;
  m.write_word(0, 1);
  m.write_byte(3, 2);
  (void)m.read_word(0);
  (void)m.read_byte(1);
  (void)m.peek(5);  // looking from outside is not a bus cycle
  m.poke(5, 1);
  EXPECT_EQ(m.counters().word_writes, 2u);
  EXPECT_EQ(m.counters().word_reads, 2u);
  m.reset_counters();
  EXPECT_EQ(m.counters().word_writes, 0u);
  EXPECT_EQ(m.counters().word_reads, 0u);
}

// Reads the first 1024 words on another thread, again and again, while `write` runs: each word
// it sees must be one of `allowed`. Under ThreadSanitizer this also proves the reads race-free.
template <class Write>
void each_word_seen_is_one_of(const Memory& m, std::initializer_list<std::uint16_t> allowed, const Write& write) {
  std::atomic<bool> reading{false}, done{false};
  std::thread reader([&] {
    while (!done.load()) {
      reading = true;  // before any assertion that could end the thread
      for (WordIndex i = 0; i < 1024; ++i) {
        const std::uint16_t w = m.peek(i);
        ASSERT_NE(std::find(allowed.begin(), allowed.end(), w), allowed.end()) << w;
      }
    }
  });
  while (!reading.load()) std::this_thread::yield();  // the writes overlap the reads
  write();
  done = true;
  reader.join();
}

// A reader sees each word either old or new, never a mix.
TEST(Memory, AnotherThreadReadsWholeWordsWhileOneWrites) {
  Memory m;
  each_word_seen_is_one_of(m, {0, 0xFFFF, 0x00FF}, [&] {
    for (int round = 0; round < 200; ++round)
      for (ByteAddress a = 0; a < 2048; a += 2) {
        m.write_word(a, round % 2 ? 0xFFFF : 0);
        m.write_word(a, 0x00FF, 0x00FF);
      }
  });
}

// A run from any word, of any length, writes exactly its words and reads them back, word for
// word as single cycles would, and leaves its neighbours as they were.
TEST(Memory, RunsFromAnyWordOfAnyLengthTouchOnlyTheirWords) {
  for (WordIndex start = 0; start < 8; ++start)
    for (std::size_t length = 0; length < 14; ++length) {
      Memory m(24);
      for (WordIndex i = 0; i < 24; ++i) m.poke(i, static_cast<std::uint16_t>(0xA000 + i));
      std::vector<std::uint16_t> run(length);
      for (std::size_t k = 0; k < length; ++k) run[k] = static_cast<std::uint16_t>(0x1000 * (k % 8) + 0x11 * k + 1);
      m.write_run(2 * start, run);
      for (WordIndex i = 0; i < 24; ++i) {
        const bool in_run = i >= start && i < start + length;
        const std::uint16_t want = in_run ? run[i - start] : static_cast<std::uint16_t>(0xA000 + i);
        ASSERT_EQ(m.peek(i), want) << "start " << start << " length " << length << " word " << i;
      }
      std::vector<std::uint16_t> back(length + 2, 0xDEAD);
      m.read_run(2 * start, std::span(back).first(length));
      for (std::size_t k = 0; k < length; ++k) ASSERT_EQ(back[k], run[k]) << "start " << start << " word " << k;
      EXPECT_EQ(back[length], 0xDEAD);  // nothing read past the run
      EXPECT_EQ(m.counters().word_writes, length);
      EXPECT_EQ(m.counters().word_reads, length);
    }
}

// The same of runs: a reader sees each word of a run either old or new.
TEST(Memory, AnotherThreadReadsWholeWordsWhileRunsAreWritten) {
  Memory m(1024);
  const std::vector<std::uint16_t> ones(1021, 0xFFFF), mixed(1021, 0x0F0F);
  each_word_seen_is_one_of(m, {0, 0xFFFF, 0x0F0F}, [&] {
    for (int round = 0; round < 400; ++round)
      m.write_run(2 * static_cast<ByteAddress>(round % 3), round % 2 ? ones : mixed);
  });
}

}  // namespace
}  // namespace fb76
