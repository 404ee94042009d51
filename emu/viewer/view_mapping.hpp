// How the viewer shows the memory: each view maps words to the pixels of a picture, on the
// CPU, so that the window shows exactly this picture at 1:1 zoom (tests compare the two).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "emu/address_map.hpp"
#include "emu/rgb.hpp"
#include "framebuffer/band_layout.hpp"
#include "framebuffer/memory.hpp"

namespace fb76 {

enum class View {
  display,    // the memory as the monitor scans it: a 512x512 picture, 2 pixels a word
  intensity,  // the band's intensity plane, display bytes
  depth,      // the band's depth plane, grey between a black and a white point, or false colour
  raw,        // every word, one pixel each, row-major, the high byte as brightness
};

const char* view_name(View view);

struct ViewSettings {
  std::uint16_t depth_black = 0xFFFF;  // the depth code shown black (65535: empty, farthest)
  std::uint16_t depth_white = 0;       // the depth code shown white
  bool false_colour = false;
};

struct ViewImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, top row first
};

// The range of the address map a view shows; nullptr for the raw view, which shows every word.
const AddressRange* view_range(const BandLayout& layout, View view);

// Where the picture of a view comes from, in words of the memory: its size.
int view_width(const BandLayout& layout, View view);
int view_height(const BandLayout& layout, const Memory& memory, View view);

// The pixel of a view's picture that holds the byte or word at `address`; nullopt when the
// view does not show it.
struct ViewPixel {
  int x, y;
};
std::optional<ViewPixel> view_pixel_of(const BandLayout& layout, View view, ByteAddress address);
// The byte address of the word (or, in the display view, the byte) under a view's pixel.
ByteAddress view_address(const BandLayout& layout, View view, int x, int y);

ViewImage map_view(const Memory& memory, const BandLayout& layout, View view, const ViewSettings& settings);

// The grey level or colour of one depth code.
Rgb depth_colour(std::uint16_t code, const ViewSettings& settings);

}  // namespace fb76
