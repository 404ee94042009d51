// The PDP-11/45's Unibus as fb76 models it: 18 address lines, so 256 KB of byte addresses
// (0-0777777), of which the top 8 KB (0760000-0777777) is the I/O page where devices answer
// at their registers. The processor therefore could not map the 256K-byte frame buffer as
// memory: it reached it through a device's registers on the I/O page (docs/machine.md).
//
// Only the I/O page is modelled: the program's own main memory below it is host memory, so an
// access there is a bus timeout, as is one to an I/O-page address no device answers.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "framebuffer/memory.hpp"

namespace fb76 {

inline constexpr ByteAddress kUnibusBytes = 01000000;  // 18 bits
inline constexpr ByteAddress kIoPage = 0760000;        // its first address

// A device that answers on the I/O page: a block of word registers from first() to last().
class UnibusDevice {
 public:
  virtual ~UnibusDevice() = default;
  virtual const char* name() const = 0;
  virtual ByteAddress first() const = 0;
  virtual ByteAddress last() const = 0;  // the even address of its last register
  // DATI: a word read of the register at `address` (even, inside the block).
  virtual std::uint16_t read(ByteAddress address) = 0;
  // DATO / DATOB: only the bits of lane_mask change (0x00FF the even byte, 0xFF00 the odd one).
  virtual void write(ByteAddress address, std::uint16_t value, std::uint16_t lane_mask) = 0;
  // The bus's INIT signal: every register to its power-up value.
  virtual void reset() = 0;
  // A run of word cycles at one register: DATO of each word in turn, or DATI into each, exactly
  // as that many write() or read() calls (the program's loops over a data register). A device
  // may do them faster; these do them one by one.
  virtual void write_run(ByteAddress address, std::span<const std::uint16_t> words);
  virtual void read_run(ByteAddress address, std::span<std::uint16_t> words);
};

class Unibus {
 public:
  // Throws std::logic_error when the device's block leaves the I/O page or overlaps another.
  void attach(UnibusDevice& device);

  std::uint16_t read_word(ByteAddress address);                  // DATI
  void write_word(ByteAddress address, std::uint16_t value);     // DATO
  void write_byte(ByteAddress address, std::uint8_t value);      // DATOB
  // A run of DATO (DATI) cycles at one address: the same as write_word (read_word) of each word.
  void write_run(ByteAddress address, std::span<const std::uint16_t> words);
  void read_run(ByteAddress address, std::span<std::uint16_t> words);
  void init();  // INIT: resets every device

  const std::vector<UnibusDevice*>& devices() const { return devices_; }

 private:
  UnibusDevice& device_at(ByteAddress address) const;  // traps as the processor would

  std::vector<UnibusDevice*> devices_;
  // The I/O page decoded once, at attach: the device answering at each word, or none. Every
  // word of a render crosses the bus, so this is a table look-up, not a search.
  std::array<UnibusDevice*, (kUnibusBytes - kIoPage) / 2> decode_{};
};

// Every word of a render crosses the bus: its cycles are defined here, inline.

inline UnibusDevice& Unibus::device_at(ByteAddress address) const {
  if (address < kIoPage || address >= kUnibusBytes) throw BusTimeoutTrap(address);
  UnibusDevice* d = decode_[(address - kIoPage) / 2];
  if (!d) throw BusTimeoutTrap(address);
  return *d;
}

inline std::uint16_t Unibus::read_word(ByteAddress address) {
  if (address & 1u) throw OddAddressTrap(address);
  return device_at(address).read(address);
}

inline void Unibus::write_word(ByteAddress address, std::uint16_t value) {
  if (address & 1u) throw OddAddressTrap(address);
  device_at(address).write(address, value, 0xFFFF);
}

}  // namespace fb76
