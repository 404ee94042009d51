// The 1976 program's routines that drive the frame buffer device, as an assembly programmer
// would write them: load the word address (and the address extension, only when it changes),
// then transfer through the data buffer; runs of words (clears, spooling, the display load)
// with auto-increment, one address load for the whole run. Every access is a Unibus cycle at
// the device's registers, which the device counts for the clock. The plane boundaries come
// from the address map.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "emu/address_map.hpp"
#include "emu/frame_buffer_device.hpp"
#include "emu/unibus.hpp"
#include "renderer/frame_buffer_port.hpp"

namespace fb76 {

class FrameBufferDriver : public FrameBufferPort {
 public:
  FrameBufferDriver(Unibus& bus, const BandLayout& layout);

  std::uint16_t read_depth(int x, int line) override;
  std::uint16_t read_intensity(int x, int line) override;
  void write_depth(int x, int line, std::uint16_t word) override;
  void write_intensity(int x, int line, std::uint16_t word) override;

  // Runs of words from `first` (a byte address of the frame buffer), with auto-increment.
  void fill(ByteAddress first, std::size_t words, std::uint16_t word);
  void write_run(ByteAddress first, std::span<const std::uint16_t> words);
  void read_run(ByteAddress first, std::span<std::uint16_t> words);

  const AddressMap& planes() const { return planes_; }

  // Forget what the device's registers hold (after a bus INIT, or another program's use).
  void forget_registers() { known_ = false; }

 private:
  void select(ByteAddress address, bool increment);

  Unibus& bus_;
  const AddressMap& planes_;
  const AddressRange& depth_;
  const AddressRange& intensity_;
  // What the program last loaded into FBCS and FBWA, so that it loads them only on a change.
  bool known_ = false;
  std::uint16_t cs_ = 0;
  std::uint16_t wa_ = 0;
};

}  // namespace fb76
