// The value labels drawn on the pixels at high zoom, as tev draws values: a tiny 3x5 dot font
// of digits and signs, laid out in one row or two so that it fits inside a pixel's square and
// scaled by whole device pixels, so that the labels are as exact as the picture.
#pragma once

#include <string>
#include <vector>

namespace fb76 {

// Labels are drawn from this zoom up (device pixels a picture pixel).
inline constexpr double kLabelZoom = 16;

struct LabelDot {
  int x, y, size;  // a square of device pixels, relative to the pixel's top-left corner
};

// The dots of `text` centred in a square of `cell` device pixels; empty when it cannot fit.
std::vector<LabelDot> label_dots(const std::string& text, int cell);

}  // namespace fb76
