#include "emu/commands/picture_strip.hpp"

#include <algorithm>

namespace fb76 {

void PictureStrip::add(std::vector<std::uint8_t> bytes, int w, int h) {
  pictures_.push_back({std::move(bytes), w, h});
  width_ += w;
  height_ = std::max(height_, h);
}

std::vector<std::uint8_t> PictureStrip::bytes() const {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0);
  int x0 = 0;
  for (const Picture& p : pictures_) {
    const int y0 = (height_ - p.h) / 2;
    for (int y = 0; y < p.h; ++y)
      std::copy_n(p.bytes.begin() + static_cast<std::ptrdiff_t>(y) * p.w, p.w,
                  out.begin() + static_cast<std::ptrdiff_t>(y0 + y) * width_ + x0);
    x0 += p.w;
  }
  return out;
}

}  // namespace fb76
