// A picture of 3 float channels in [0, 1], rows top to bottom: what the plots and the commands'
// study pictures are drawn on, and lettered (framebuffer/image_library.hpp), before they are
// written as 8-bit PNG.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fb76 {

struct RgbImage {
  using Colour = std::array<float, 3>;
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 a pixel

  RgbImage(int w, int h, Colour background);
  // From 8-bit RGB bytes (3 a pixel, as bytes() gives them).
  static RgbImage from_bytes(int w, int h, const std::vector<std::uint8_t>& bytes);

  void set(int x, int y, Colour c);                        // outside the picture: nothing
  void fill(int x0, int y0, int x1, int y1, Colour c);     // [x0, x1) x [y0, y1), clipped
  Colour at(int x, int y) const;                           // inside the picture
  // A quarter turn to the left (counter-clockwise): the top row becomes the left column.
  RgbImage turned_left() const;
  // `other` with its top left corner at (x, y), clipped.
  void paste(int x, int y, const RgbImage& other);
  std::vector<std::uint8_t> bytes() const;  // 8 bits a channel, rounded
};

}  // namespace fb76
