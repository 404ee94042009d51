// The frame buffer memory: 16-bit words addressed by PDP-11 byte address. Word accesses at odd
// addresses and beyond the end of memory trap, as on the Unibus (docs/memory-and-bands.md).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "framebuffer/bus_monitor.hpp"

namespace fb76 {

using WordIndex = std::uint32_t;

// 0777776 octal is the last word of the 18-bit space; 01000000 octal is 256 KiB.
inline constexpr ByteAddress kUtahMemoryBytes = 01000000;
inline constexpr std::size_t kUtahMemoryWords = kUtahMemoryBytes / 2;

// DEC's notation: a leading 0, then the octal digits (0 itself is "0").
std::string octal(ByteAddress address);

// A fault the emulated machine sees (not a host failure).
class MemoryTrap : public std::runtime_error {
 public:
  MemoryTrap(const std::string& what, ByteAddress address)
      : std::runtime_error(what), address_(address) {}
  ByteAddress address() const { return address_; }

 private:
  ByteAddress address_;
};

class OddAddressTrap : public MemoryTrap {
 public:
  explicit OddAddressTrap(ByteAddress address);
};

class BusTimeoutTrap : public MemoryTrap {
 public:
  explicit BusTimeoutTrap(ByteAddress address);
};

// Counts of word cycles on the memory bus since the last reset.
struct MemoryCounters {
  std::uint64_t word_reads = 0;
  std::uint64_t word_writes = 0;
};

// One writer thread (the renderer) and any number of reader threads (the viewer). Words are
// relaxed atomics, so a concurrent reader sees each word either old or new (no data race) and
// may see a torn picture, as a real display would.
class Memory {
 public:
  explicit Memory(std::size_t words = kUtahMemoryWords);

  std::size_t size_words() const { return size_words_; }
  std::size_t size_bytes() const { return size_words_ * 2; }

  // A bus cycle: counted, checked for odd and non-existent addresses.
  std::uint16_t read_word(ByteAddress address);
  // Only the bits set in lane_mask change: 0x00FF is the low (even) byte, 0xFF00 the high one.
  void write_word(ByteAddress address, std::uint16_t value, std::uint16_t lane_mask = 0xFFFF);
  std::uint8_t read_byte(ByteAddress address);
  void write_byte(ByteAddress address, std::uint8_t value);

  // Looking at the memory from outside the machine (viewer, dumps): not a bus cycle, not
  // counted, safe from any thread.
  std::uint16_t peek(WordIndex index) const;
  void poke(WordIndex index, std::uint16_t value);

  MemoryCounters counters() const;
  void reset_counters();

  // Watches the reads and writes from now on (nullptr: none). Set it before the writing thread starts.
  void set_monitor(BusMonitor* monitor) { monitor_ = monitor; }
  bool monitored() const { return monitor_ != nullptr; }

  // Word cycles at consecutive addresses from `first`, each counted as write_word (read_word)
  // would, but checked once: the run must lie inside the memory. For a device's auto-incremented
  // runs (emu/frame_buffer_device.hpp). Watched word by word, unless the monitor takes runs
  // whole (runs_whole()); then it hears of a run of writes once (BusMonitor::takes_runs).
  void write_run(ByteAddress first, std::span<const std::uint16_t> words);
  void read_run(ByteAddress first, std::span<std::uint16_t> words);
  // Whether a run would go as one block now: nothing watches the memory, or its monitor takes
  // runs whole. A device that found so carries its run out with write_block (read_block), the
  // same as write_run then, so that the decision cannot change under it.
  bool runs_whole() const { return !monitor_ || monitor_->takes_runs(); }
  void write_block(ByteAddress first, std::span<const std::uint16_t> words);
  void read_block(ByteAddress first, std::span<std::uint16_t> words);

 private:
  WordIndex checked_index(ByteAddress address) const;
  void count(std::atomic<std::uint64_t>& counter);

  std::size_t size_words_;
  std::unique_ptr<std::atomic<std::uint16_t>[]> words_;
  std::atomic<std::uint64_t> reads_{0};
  std::atomic<std::uint64_t> writes_{0};
  BusMonitor* monitor_ = nullptr;
};

// The bus cycles are defined here, inline: every word of a render is one.

inline WordIndex Memory::checked_index(ByteAddress address) const {
  // The processor checks alignment before it starts a bus cycle, so an odd address traps as odd
  // even where no memory answers.
  if (address & 1u) throw OddAddressTrap(address);
  if (address >= size_bytes()) throw BusTimeoutTrap(address);
  return address >> 1;
}

inline void Memory::write_run(ByteAddress first, std::span<const std::uint16_t> words) {
  if (runs_whole()) return write_block(first, words);
  if (words.empty()) return;
  checked_index(first + 2 * static_cast<ByteAddress>(words.size() - 1));  // the last word
  for (std::size_t k = 0; k < words.size(); ++k) write_word(first + 2 * static_cast<ByteAddress>(k), words[k]);
}

inline void Memory::read_run(ByteAddress first, std::span<std::uint16_t> words) {
  if (runs_whole()) return read_block(first, words);
  if (words.empty()) return;
  checked_index(first + 2 * static_cast<ByteAddress>(words.size() - 1));
  for (std::size_t k = 0; k < words.size(); ++k) words[k] = read_word(first + 2 * static_cast<ByteAddress>(k));
}

inline void Memory::write_block(ByteAddress first, std::span<const std::uint16_t> words) {
  if (words.empty()) return;
  checked_index(first + 2 * static_cast<ByteAddress>(words.size() - 1));  // the last word
  if (monitor_) monitor_->before_write_run(first, words.size());
  std::atomic<std::uint16_t>* at = &words_[checked_index(first)];
  for (const std::uint16_t w : words) (at++)->store(w, std::memory_order_relaxed);
  writes_.store(writes_.load(std::memory_order_relaxed) + words.size(), std::memory_order_relaxed);
}

inline void Memory::read_block(ByteAddress first, std::span<std::uint16_t> words) {
  if (words.empty()) return;
  checked_index(first + 2 * static_cast<ByteAddress>(words.size() - 1));
  const std::atomic<std::uint16_t>* at = &words_[checked_index(first)];
  for (std::uint16_t& w : words) w = (at++)->load(std::memory_order_relaxed);
  reads_.store(reads_.load(std::memory_order_relaxed) + words.size(), std::memory_order_relaxed);
}

// Only the renderer thread counts, so a load and a store (no locked read-modify-write) suffice.
inline void Memory::count(std::atomic<std::uint64_t>& counter) {
  counter.store(counter.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

inline std::uint16_t Memory::read_word(ByteAddress address) {
  const WordIndex i = checked_index(address);
  count(reads_);
  const std::uint16_t word = words_[i].load(std::memory_order_relaxed);
  if (monitor_) monitor_->after_read(address, word);
  return word;
}

inline void Memory::write_word(ByteAddress address, std::uint16_t value, std::uint16_t lane_mask) {
  const WordIndex i = checked_index(address);
  const auto merged = [&](std::uint16_t old) {
    return static_cast<std::uint16_t>((old & ~lane_mask) | (value & lane_mask));
  };
  if (monitor_) {
    const std::uint16_t old = words_[i].load(std::memory_order_relaxed);
    monitor_->before_write(address, old, merged(old));
  }
  count(writes_);
  // Loaded (again) after the monitor: the viewer may deposit a word while it holds the write.
  words_[i].store(merged(words_[i].load(std::memory_order_relaxed)), std::memory_order_relaxed);
}

}  // namespace fb76
