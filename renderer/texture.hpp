// A texture pattern: a grid of luminance texels in [0, 1] held in host memory (the PDP-11's
// main memory, not the frame buffer), keyed to the surface by its patch parameters:
// u runs along the texture's columns (x), v down its rows (y); texel (i, j) covers
// [i/W, (i+1)/W) x [j/H, (j+1)/H), its centre at ((i + 1/2)/W, (j + 1/2)/H).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "renderer/float_ops.hpp"
#include "renderer/real.hpp"

namespace fb76 {

enum class WrapMode { repeat, clamp };

class Texture {
 public:
  Texture(int width, int height, std::vector<float> texels, WrapMode wrap = WrapMode::repeat);
  // Different wraps across (s, columns) and down (t, rows): an environment map repeats in
  // azimuth and clamps at the poles.
  Texture(int width, int height, std::vector<float> texels, WrapMode wrap_s, WrapMode wrap_t);

  int width() const { return width_; }
  int height() const { return height_; }
  WrapMode wrap_s() const { return wrap_s_; }
  WrapMode wrap_t() const { return wrap_t_; }
  // Its texels, row by row.
  std::span<const float> texels() const { return {texels_.data(), static_cast<std::size_t>(width_) * height_}; }
  // Past the last texel the texture holds kPadding more, all zero, so that a read of eight
  // texels at once that runs past a row's end stays inside (renderer/texture_rows.hpp).
  static constexpr std::size_t kPadding = 8;

  // The texel at integer coordinates, wrapped or clamped as the texture says.
  float texel(int i, int j) const { return row(j)[column(i)]; }
  // The same in two steps, for sums that walk along a row: the row's texels, then a column.
  const float* row(int j) const {
    return texels_.data() + static_cast<std::size_t>(j >= 0 && j < height_ ? j : wrapped(j, height_, wrap_t_)) * width_;
  }
  int column(int i) const { return i >= 0 && i < width_ ? i : wrapped(i, width_, wrap_s_); }
  // Bilinear reconstruction at texel-space position (s, t) = (u W, v H).
  Real bilinear(Real s, Real t) const;
  // Whether a reconstruction anywhere in [s0, s1] x [t0, t1] reads only texels that neither
  // wrap nor are clamped: (s, t) in [1/2, W - 1/2) x [1/2, H - 1/2). The texture filter then
  // reads them in place (renderer/texture_filter.cpp).
  bool inside(Real s0, Real s1, Real t0, Real t1) const {
    return s0 >= Real(0.5) && s1 < width_ - Real(0.5) && t0 >= Real(0.5) && t1 < height_ - Real(0.5);
  }
  // Its arithmetic: the offsets to texel centres, the clamps, the fractions, three blends.
  static constexpr FloatOps kBilinearOps{.add = 13, .mul = 6};

 private:
  static int wrapped(int i, int n, WrapMode wrap);
  // The bilinear blend of columns c0, c1 of two rows, at fractions ax across and ay down.
  static Real blend(const float* row0, const float* row1, int c0, int c1, Real ax, Real ay) {
    return (1 - ay) * ((1 - ax) * row0[c0] + ax * row0[c1]) + ay * ((1 - ax) * row1[c0] + ax * row1[c1]);
  }

  int width_, height_;
  std::vector<float> texels_;
  WrapMode wrap_s_, wrap_t_;
};

}  // namespace fb76
