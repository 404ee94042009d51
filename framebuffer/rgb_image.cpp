#include "framebuffer/rgb_image.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fb76 {

namespace {
std::size_t offset(int width, int x, int y) { return (static_cast<std::size_t>(y) * width + x) * 3; }
}  // namespace

RgbImage::RgbImage(int w, int h, Colour background) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("RgbImage: a negative size");
  rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(background.begin(), background.end(), rgb.begin() + i);
}

RgbImage RgbImage::from_bytes(int w, int h, const std::vector<std::uint8_t>& bytes) {
  RgbImage image(w, h, {0, 0, 0});
  if (bytes.size() != image.rgb.size()) throw std::invalid_argument("RgbImage::from_bytes: the bytes do not match the size");
  std::transform(bytes.begin(), bytes.end(), image.rgb.begin(), [](std::uint8_t b) { return b / 255.0f; });
  return image;
}

void RgbImage::set(int x, int y, Colour c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::copy(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(offset(width, x, y)));
}

void RgbImage::fill(int x0, int y0, int x1, int y1, Colour c) {
  for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) set(x, y, c);
}

RgbImage::Colour RgbImage::at(int x, int y) const {
  const std::size_t i = offset(width, x, y);
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

RgbImage RgbImage::turned_left() const {
  RgbImage turned(height, width, {0, 0, 0});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) turned.set(y, width - 1 - x, at(x, y));
  return turned;
}

void RgbImage::paste(int x, int y, const RgbImage& other) {
  for (int oy = 0; oy < other.height; ++oy)
    for (int ox = 0; ox < other.width; ++ox) set(x + ox, y + oy, other.at(ox, oy));
}

std::vector<std::uint8_t> RgbImage::bytes() const {
  std::vector<std::uint8_t> out(rgb.size());
  std::transform(rgb.begin(), rgb.end(), out.begin(), [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  });
  return out;
}

}  // namespace fb76
