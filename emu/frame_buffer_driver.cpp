#include "emu/frame_buffer_driver.hpp"

#include <algorithm>
#include <array>
#include <span>

namespace fb76 {

FrameBufferDriver::FrameBufferDriver(Unibus& bus, const BandLayout& layout)
    : bus_(bus), planes_(address_map(layout, MemoryContents::planes)),
      depth_(planes_.range(Region::depth_plane)), intensity_(planes_.range(Region::intensity_plane)) {}

void FrameBufferDriver::select(ByteAddress address, bool increment) {
  const std::uint32_t word = address / 2;
  const auto cs = static_cast<std::uint16_t>((increment ? kCsInc : 0) | ((word >> 16) << kCsXaShift));
  const auto wa = static_cast<std::uint16_t>(word & 0xFFFF);
  if (!known_ || cs != cs_) bus_.write_word(kFBCS, cs);
  if (!known_ || wa != wa_) bus_.write_word(kFBWA, wa);
  known_ = true, cs_ = cs, wa_ = wa;
}

std::uint16_t FrameBufferDriver::read_depth(int x, int line) {
  select(pixel_address(depth_, planes_.line_pixels, x, line), false);
  return bus_.read_word(kFBDB);
}

std::uint16_t FrameBufferDriver::read_intensity(int x, int line) {
  select(pixel_address(intensity_, planes_.line_pixels, x, line), false);
  return bus_.read_word(kFBDB);
}

void FrameBufferDriver::write_depth(int x, int line, std::uint16_t word) {
  select(pixel_address(depth_, planes_.line_pixels, x, line), false);
  bus_.write_word(kFBDB, word);
}

void FrameBufferDriver::write_intensity(int x, int line, std::uint16_t word) {
  select(pixel_address(intensity_, planes_.line_pixels, x, line), false);
  bus_.write_word(kFBDB, word);
}

// After a run the device's address has moved on by the run's length; the program knows that
// only as "somewhere else", so it loads the registers again before the next access.
void FrameBufferDriver::fill(ByteAddress first, std::size_t words, std::uint16_t word) {
  select(first, true);
  std::array<std::uint16_t, 1024> same;  // the program's loop, a bus run at a time
  same.fill(word);
  for (std::size_t done = 0; done < words;) {
    const std::size_t n = std::min(same.size(), words - done);
    bus_.write_run(kFBDB, std::span(same).first(n));
    done += n;
  }
  known_ = false;
}

void FrameBufferDriver::write_run(ByteAddress first, std::span<const std::uint16_t> words) {
  select(first, true);
  bus_.write_run(kFBDB, words);
  known_ = false;
}

void FrameBufferDriver::read_run(ByteAddress first, std::span<std::uint16_t> words) {
  select(first, true);
  bus_.read_run(kFBDB, words);
  known_ = false;
}

}  // namespace fb76
