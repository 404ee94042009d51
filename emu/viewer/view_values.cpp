#include "emu/viewer/view_values.hpp"

#include <cstdio>
#include <cstdlib>

#include "framebuffer/word.hpp"

namespace fb76 {

ValuePlane view_values(const Memory& memory, const BandLayout& layout, View view) {
  ValuePlane v;
  v.width = view_width(layout, view);
  v.height = view_height(layout, memory, view);
  v.values.resize(static_cast<std::size_t>(v.width) * v.height);
  const AddressRange* range = view_range(layout, view);
  const WordIndex base = range ? range->first / 2 : 0;
  v.clear = view == View::depth ? 0xFFFF : 0;
  v.largest = view == View::display ? 255 : 0xFFFF;
  for (std::size_t p = 0; p < v.values.size(); ++p) {
    if (view == View::display) {
      const std::uint16_t word = memory.peek(static_cast<WordIndex>(base + p / 2));
      v.values[p] = p % 2 ? word >> 8 : word & 0xFF;  // the left pixel in the low byte
    } else {
      v.values[p] = memory.peek(static_cast<WordIndex>(base + p));
    }
  }
  return v;
}

std::string value_text(int value, const ValuePlane& plane, NumberBase base) {
  char text[16];
  const int magnitude = std::abs(value);
  const char* sign = !plane.is_signed ? "" : value < 0 ? "-" : value > 0 ? "+" : "";
  if (base == NumberBase::decimal) {
    std::snprintf(text, sizeof text, "%s%d", sign, magnitude);
  } else if (plane.largest <= 255 && !plane.is_signed) {
    std::snprintf(text, sizeof text, "%03o", magnitude);
  } else if (plane.is_signed) {
    std::snprintf(text, sizeof text, "%s%o", sign, magnitude);
  } else {
    std::snprintf(text, sizeof text, "%06o", magnitude);
  }
  return text;
}

}  // namespace fb76
