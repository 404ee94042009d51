#include "renderer/texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/int_floor.hpp"

namespace fb76 {

Texture::Texture(int width, int height, std::vector<float> texels, WrapMode wrap)
    : Texture(width, height, std::move(texels), wrap, wrap) {}

Texture::Texture(int width, int height, std::vector<float> texels, WrapMode wrap_s, WrapMode wrap_t)
    : width_(width), height_(height), texels_(std::move(texels)), wrap_s_(wrap_s), wrap_t_(wrap_t) {
  if (width <= 0 || height <= 0 || texels_.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("texture: the texels do not match the size");
  // The filters rely on it: a texel outside the kernel, weighted zero, must add nothing.
  if (!std::all_of(texels_.begin(), texels_.end(), [](float x) { return std::isfinite(x); }))
    throw std::invalid_argument("texture: a texel is not a finite number");
  texels_.resize(texels_.size() + kPadding, 0.0f);
}

int Texture::wrapped(int i, int n, WrapMode wrap) {
  if (wrap == WrapMode::clamp) return std::clamp(i, 0, n - 1);
  i %= n;
  return i < 0 ? i + n : i;
}

Real Texture::bilinear(Real s, Real t) const {
  // Texel centres sit at half-integers.
  const Real x = s - Real(0.5), y = t - Real(0.5);
  // Far outside the texture (a huge footprint) the integer conversion must not overflow.
  const Real limit = 1e9;
  const int i = floor_int(std::clamp(x, -limit, limit)), j = floor_int(std::clamp(y, -limit, limit));
  const Real fx = std::abs(x) < limit ? Real(i) : std::floor(x), fy = std::abs(y) < limit ? Real(j) : std::floor(y);
  const Real ax = x - fx, ay = y - fy;
  const float *row0 = row(j), *row1 = row(j + 1);
  const int c0 = column(i), c1 = column(i + 1);
  return blend(row0, row1, c0, c1, ax, ay);
}

}  // namespace fb76
