// The host-side picture that finished bands are spooled out to: in 1976 the film recorder or
// the disk. It keeps the intensity words, and also the depth words so that they can be
// exported and measured (the 1976 machine had no use for them after a band).
#pragma once

#include <cstdint>
#include <vector>

#include "framebuffer/word.hpp"

namespace fb76 {

struct Film {
  Film(int width_, int height_)
      : width(width_), height(height_),
        intensity(static_cast<std::size_t>(width_) * height_, 0),
        depth(static_cast<std::size_t>(width_) * height_, DepthWord::max_code) {}

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }

  // The 8-bit display picture, row-major, one byte a pixel.
  std::vector<std::uint8_t> display_bytes() const;
  // The same two bytes a word, as the memory holds it for the monitor: the first pixel of each
  // pair in the low byte (the PDP-11's byte order).
  std::vector<std::uint16_t> display_words() const;

  int width;
  int height;
  std::vector<std::uint16_t> intensity;
  std::vector<std::uint16_t> depth;
};

}  // namespace fb76
