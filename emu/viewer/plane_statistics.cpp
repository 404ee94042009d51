#include "emu/viewer/plane_statistics.hpp"

#include <algorithm>

namespace fb76 {

PlaneStatistics plane_statistics(const ValuePlane& plane, std::optional<PixelRect> rect) {
  PixelRect r = rect.value_or(PixelRect{0, 0, plane.width - 1, plane.height - 1});
  const int x0 = std::max(0, std::min(r.x0, r.x1)), x1 = std::min(plane.width - 1, std::max(r.x0, r.x1));
  const int y0 = std::max(0, std::min(r.y0, r.y1)), y1 = std::min(plane.height - 1, std::max(r.y0, r.y1));
  PlaneStatistics s;
  double sum = 0;
  const double span = static_cast<double>(plane.largest) - plane.smallest + 1;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      ++s.pixels;
      const int v = plane.at(x, y);
      if (v == plane.clear) continue;
      s.min = s.drawn ? std::min(s.min, v) : v;
      s.max = s.drawn ? std::max(s.max, v) : v;
      ++s.drawn;
      sum += v;
      const auto bin = static_cast<std::size_t>((v - plane.smallest) / span * PlaneStatistics::kBins);
      ++s.histogram[std::min<std::size_t>(bin, PlaneStatistics::kBins - 1)];
    }
  if (s.drawn) s.mean = sum / static_cast<double>(s.drawn);
  return s;
}

}  // namespace fb76
