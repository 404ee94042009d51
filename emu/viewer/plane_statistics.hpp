// Statistics and a histogram of the values a view shows, over the whole plane or a rectangle
// dragged on the picture: how many pixels, how many are drawn (hold another value than the
// cleared plane's), and the smallest, largest and mean value of the drawn ones.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "emu/viewer/view_values.hpp"

namespace fb76 {

struct PixelRect {
  int x0, y0, x1, y1;  // inclusive corners, in picture pixels, in any order
};

struct PlaneStatistics {
  static constexpr int kBins = 64;
  std::uint64_t pixels = 0;
  std::uint64_t drawn = 0;
  int min = 0, max = 0;  // of the drawn values (0 when none is drawn)
  double mean = 0;
  std::array<std::uint64_t, kBins> histogram{};  // of the drawn values, smallest..largest in kBins bins
};

// `rect` is clipped to the plane; nullopt: the whole plane.
PlaneStatistics plane_statistics(const ValuePlane& plane, std::optional<PixelRect> rect = std::nullopt);

}  // namespace fb76
