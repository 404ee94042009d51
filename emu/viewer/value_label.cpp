#include "emu/viewer/value_label.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace fb76 {

namespace {

constexpr int kGlyphWidth = 3, kGlyphHeight = 5, kGap = 1;

// Each glyph's five rows, three bits a row (the high bit is the left dot).
std::array<std::uint8_t, 5> glyph(char c) {
  switch (c) {
    case '0': return {7, 5, 5, 5, 7};
    case '1': return {2, 6, 2, 2, 7};
    case '2': return {7, 1, 7, 4, 7};
    case '3': return {7, 1, 3, 1, 7};
    case '4': return {5, 5, 7, 1, 1};
    case '5': return {7, 4, 7, 1, 7};
    case '6': return {7, 4, 7, 5, 7};
    case '7': return {7, 1, 1, 2, 2};
    case '8': return {7, 5, 7, 5, 7};
    case '9': return {7, 5, 7, 1, 7};
    case '-': return {0, 0, 7, 0, 0};
    case '+': return {0, 2, 7, 2, 0};
    default: return {0, 0, 0, 0, 0};
  }
}

}  // namespace

std::vector<LabelDot> label_dots(const std::string& text, int cell) {
  if (text.empty()) return {};
  const int n = static_cast<int>(text.size());
  // One row, else two (the second holding the rest), whichever allows the larger dots.
  int best_rows = 0, best_scale = 0;
  for (int rows = 1; rows <= 2; ++rows) {
    const int columns = (n + rows - 1) / rows;
    const int w = columns * (kGlyphWidth + kGap) - kGap, h = rows * (kGlyphHeight + kGap) - kGap;
    const int scale = (cell - 2) / std::max(w, h);  // a dot of margin around the label
    if (scale > best_scale) best_rows = rows, best_scale = scale;
  }
  if (best_scale < 1) return {};
  const int columns = (n + best_rows - 1) / best_rows;
  const int s = best_scale;
  const int block_h = (best_rows * (kGlyphHeight + kGap) - kGap) * s;
  std::vector<LabelDot> dots;
  for (int row = 0; row < best_rows; ++row) {
    const std::string part = text.substr(static_cast<std::size_t>(row * columns), static_cast<std::size_t>(columns));
    const int w = (static_cast<int>(part.size()) * (kGlyphWidth + kGap) - kGap) * s;
    const int x0 = (cell - w) / 2, y0 = (cell - block_h) / 2 + row * (kGlyphHeight + kGap) * s;
    for (std::size_t k = 0; k < part.size(); ++k) {
      const auto rows = glyph(part[k]);
      for (int gy = 0; gy < kGlyphHeight; ++gy)
        for (int gx = 0; gx < kGlyphWidth; ++gx)
          if (rows[static_cast<std::size_t>(gy)] & (4 >> gx))
            dots.push_back({x0 + (static_cast<int>(k) * (kGlyphWidth + kGap) + gx) * s, y0 + gy * s, s});
    }
  }
  return dots;
}

}  // namespace fb76
