// The number behind each pixel of a view's picture: the display byte, the intensity or depth
// word, the raw word, or (comparing with a reference picture) a reference byte or a signed
// difference. The value labels, the statistics and the histogram read these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emu/viewer/view_mapping.hpp"

namespace fb76 {

struct ValuePlane {
  int width = 0, height = 0;
  std::vector<int> values;  // row-major, top row first
  int smallest = 0, largest = 65535;  // the range the values can take (for the histogram)
  int clear = 0;  // the value a cleared plane holds: a pixel holding another is drawn
  bool is_signed = false;  // a difference: shown with its sign
  int at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

ValuePlane view_values(const Memory& memory, const BandLayout& layout, View view);

enum class NumberBase { octal, decimal };

// A value as the labels write it: octal without a leading 0 (a word in six digits, a byte in
// three), or decimal; a difference with its sign.
std::string value_text(int value, const ValuePlane& plane, NumberBase base);

}  // namespace fb76
