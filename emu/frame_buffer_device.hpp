// The frame buffer as a Unibus device: three registers on the I/O page through which the
// processor reaches the words of the 256K-byte memory. The 1976 register layout is not known;
// this one is a reconstruction in DEC's manner (a control and status register with the
// address extension bits, a word address register, a data buffer register that can
// auto-increment), documented with its reasons in docs/machine.md. Its registers are declared
// as a table (name, octal address, width, reset value, fields), as SIMH declares a device's.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "emu/unibus.hpp"
#include "framebuffer/memory.hpp"

namespace fb76 {

inline constexpr ByteAddress kFrameBufferBase = 0764000;  // fb76's choice on the I/O page

inline constexpr ByteAddress kFBCS = kFrameBufferBase;      // control and status
inline constexpr ByteAddress kFBWA = kFrameBufferBase + 2;  // word address, bits 15:0
inline constexpr ByteAddress kFBDB = kFrameBufferBase + 4;  // data buffer

// FBCS bits.
inline constexpr std::uint16_t kCsInc = 0000001;   // auto-increment the address after each FBDB transfer
inline constexpr std::uint16_t kCsXa = 0000016;    // word address bits 18:16
inline constexpr int kCsXaShift = 1;
inline constexpr std::uint16_t kCsIe = 0000100;    // interrupt enable (kept; no interrupt is raised)
inline constexpr std::uint16_t kCsRdy = 0000200;   // ready: always set, the memory answers in the cycle

struct RegisterField {
  const char* name;
  int low_bit;
  int bits;
  const char* access;  // "r/w", "r"
  const char* meaning;
};

struct RegisterInfo {
  const char* name;
  ByteAddress address;
  int width;
  std::uint16_t reset;
  std::uint16_t writable;  // the bits a write changes
  std::span<const RegisterField> fields;
  const char* meaning;
};

std::span<const RegisterInfo> frame_buffer_registers();

// What the program used the device for, so that the clock can charge each part.
enum class BusUse { render, clear, spool, display_load };
inline constexpr std::size_t kBusUses = 4;
const char* bus_use_name(BusUse use);

// Unibus cycles at the device's registers (every one a DATI or a DATO).
struct DeviceTransfers {
  std::uint64_t status = 0;         // FBCS reads and writes
  std::uint64_t address_loads = 0;  // FBWA writes (and reads)
  std::uint64_t data_reads = 0;     // FBDB reads: a frame-buffer word read
  std::uint64_t data_writes = 0;    // FBDB writes: a frame-buffer word written

  std::uint64_t total() const { return status + address_loads + data_reads + data_writes; }
  DeviceTransfers& operator+=(const DeviceTransfers& o);
};

class FrameBufferDevice : public UnibusDevice {
 public:
  explicit FrameBufferDevice(Memory& memory) : memory_(memory) {}

  const char* name() const override { return "FB"; }
  ByteAddress first() const override { return kFBCS; }
  ByteAddress last() const override { return kFBDB; }
  std::uint16_t read(ByteAddress address) override;
  void write(ByteAddress address, std::uint16_t value, std::uint16_t lane_mask) override;
  void reset() override;
  // Runs at FBDB with auto-increment on, in an unwatched memory, move the words in blocks:
  // the same words, registers and counts as one cycle at a time, which every other run takes.
  void write_run(ByteAddress address, std::span<const std::uint16_t> words) override;
  void read_run(ByteAddress address, std::span<std::uint16_t> words) override;

  // Which part of the job the coming transfers belong to (set by the band program).
  void set_use(BusUse use) { use_ = use; }
  const std::array<DeviceTransfers, kBusUses>& transfers() const { return transfers_; }
  DeviceTransfers total_transfers() const;

  Memory& memory() { return memory_; }

 private:
  std::uint32_t word_address() const;
  void set_word_address(std::uint32_t address);  // modulo the 19 bits of XA:WA
  void advance();
  // How many words from the current address a block may move: none when the run must go a
  // cycle at a time (another register, no auto-increment, a monitor that hears every word:
  // Memory::runs_whole), and never past the memory's end (where the next cycle traps) nor
  // across the wrap of the 19-bit address.
  std::size_t block_room(ByteAddress address, std::size_t wanted) const;
  DeviceTransfers& count() { return transfers_[static_cast<std::size_t>(use_)]; }

  Memory& memory_;
  std::uint16_t cs_ = kCsRdy;
  std::uint16_t wa_ = 0;
  BusUse use_ = BusUse::render;
  std::array<DeviceTransfers, kBusUses> transfers_{};
};

}  // namespace fb76
