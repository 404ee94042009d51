// Each texture row's columns under the kernel, several rows in lanes
// (renderer/texture_columns.hpp): every width gives the same columns, each row's are those of
// the bands worked out for that row alone, in plain double, with the library's floor and ceil,
// and no column left out weighs anything.
#include "renderer/texture_columns.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "renderer/lane_builds.hpp"

namespace fb76 {
namespace {

// Random footprints: any orientation, from a fraction of a texel a pixel to thousands, both
// kernels' radii, strides 1 to 5, up to 70 rows; some maps nearly level in a direction (a band
// that does not narrow).
std::vector<RowColumnsIn> cases(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), centre(-50, 300), scale(-6, 3);
  std::uniform_int_distribution<int> stride_of(1, 5), rows_of(1, 70), first_row(-80, 300);
  std::vector<RowColumnsIn> out;
  for (int k = 0; k < 2000; ++k) {
    const auto coefficient = [&] {
      const double sign = unit(rng) < 0.5 ? -1 : 1;
      return unit(rng) < 0.05 ? sign * 1e-12 : sign * std::pow(10.0, scale(rng));
    };
    const double radius = unit(rng) < 0.5 ? 1.0 : 0.5;
    // A braced list's numbers are drawn in its order; a call's arguments in none, so the bands'
    // coefficients are drawn first.
    const double cs = centre(rng), ct = centre(rng);
    const double x_slope = coefficient(), x_offset = coefficient(), y_slope = coefficient(), y_offset = coefficient();
    out.push_back({cs, ct, column_band(x_slope, x_offset, radius), column_band(y_slope, y_offset, radius),
                   first_row(rng), stride_of(rng), rows_of(rng)});
  }
  return out;
}

// Row k of the case, alone.
void expected(const RowColumnsIn& in, int k, int& first, int& last) {
  const double dt = (in.j0 + k * in.stride) + 0.5 - in.ct;
  double lo = -kColumnLimit, hi = kColumnLimit;
  for (const ColumnBand& b : {in.x, in.y}) {
    if (!b.narrows) continue;
    lo = std::max(lo, b.centre_per_dt * dt - b.half), hi = std::min(hi, b.centre_per_dt * dt + b.half);
  }
  if (!(lo <= hi)) {
    first = 1, last = 0;
    return;
  }
  first = static_cast<int>(std::ceil(std::clamp(lo + in.cs - 0.5 - kColumnMargin, -kColumnLimit, kColumnLimit)));
  last = static_cast<int>(std::floor(std::clamp(hi + in.cs - 0.5 + kColumnMargin, -kColumnLimit, kColumnLimit)));
}

std::vector<int> room(const RowColumnsIn& in) { return std::vector<int>(static_cast<std::size_t>(in.rows + kColumnsGroup)); }

TEST(TextureColumns, EachRowsColumnsAreThoseOfItsBandsAlone) {
  int empty = 0, level = 0;
  for (const RowColumnsIn& in : cases(3)) {
    std::vector<int> first = room(in), last = room(in);
    columns_under_kernel(in, first.data(), last.data());
    level += !in.x.narrows || !in.y.narrows;
    for (int k = 0; k < in.rows; ++k) {
      int f, l;
      expected(in, k, f, l);
      ASSERT_EQ(first[static_cast<std::size_t>(k)], f) << "row " << k;
      ASSERT_EQ(last[static_cast<std::size_t>(k)], l) << "row " << k;
      empty += f > l;
    }
  }
  EXPECT_GT(empty, 1000);  // rows beyond the footprint were met
  EXPECT_GT(level, 100);   // and bands that do not narrow
}

// What the narrowed columns stand for: a column left out of a row weighs nothing. Its x and y as
// the row sums compute them (renderer/texture_rows.cpp): the pyramid's weight
// 1 - max(|x|, |y|) is not positive there, the box's max(|x|, |y|) is over its radius.
// Footprints of any orientation and size, their maps' coefficients known.
TEST(TextureColumns, AColumnLeftOutWeighsNothing) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1), centre(-50, 300), scale(-4, 2);
  const auto coefficient = [&] {
    const double sign = unit(rng) < 0.5 ? -1 : 1;  // drawn before the size, on every compiler
    return sign * std::pow(10.0, scale(rng));
  };
  int checked = 0;
  for (int n = 0; n < 1000; ++n) {
    const bool pyramid = unit(rng) < 0.5;
    const double radius = pyramid ? 1.0 : 0.5;
    const double i00 = coefficient(), i01 = coefficient(), i10 = coefficient(), i11 = coefficient();
    const RowColumnsIn in{centre(rng), centre(rng), column_band(i00, i01, radius), column_band(i10, i11, radius),
                          static_cast<int>(centre(rng)), 1, 40};
    std::vector<int> first = room(in), last = room(in);
    columns_under_kernel(in, first.data(), last.data());
    for (int k = 0; k < in.rows; ++k) {
      const double dt = (in.j0 + k) + 0.5 - in.ct;
      const double x_dt = i01 * dt, y_dt = i11 * dt;
      const auto weighs = [&](int i) {
        const double ds = i + 0.5 - in.cs;
        const double m = std::max(std::abs(i00 * ds + x_dt), std::abs(i10 * ds + y_dt));
        return pyramid ? 1 - m > 0 : m <= radius;
      };
      // Every column within 200 of the footprint's centre, on rows with columns and on rows
      // without (where a narrow band's only weighing column would be lost).
      const int f = first[static_cast<std::size_t>(k)], l = last[static_cast<std::size_t>(k)];
      for (int i = static_cast<int>(in.cs) - 200; i <= static_cast<int>(in.cs) + 200; ++i) {
        if (i >= f && i <= l) continue;
        ASSERT_FALSE(weighs(i)) << "column " << i << " outside row " << k << "'s " << f << " .. " << l;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000000);
}

TEST(TextureColumns, EveryWidthGivesTheSameColumns) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  const bool eight = avx512_lanes_available();
  for (const RowColumnsIn& in : cases(7)) {
    std::vector<int> f2 = room(in), l2 = room(in), f4 = room(in), l4 = room(in), f8 = room(in), l8 = room(in);
    columns_under_kernel_2(in, f2.data(), l2.data());
    columns_under_kernel_4(in, f4.data(), l4.data());
    if (eight) columns_under_kernel_8(in, f8.data(), l8.data());
    for (int k = 0; k < in.rows; ++k) {
      const auto at = static_cast<std::size_t>(k);
      ASSERT_EQ(f2[at], f4[at]);
      ASSERT_EQ(l2[at], l4[at]);
      if (!eight) continue;
      ASSERT_EQ(f2[at], f8[at]);
      ASSERT_EQ(l2[at], l8[at]);
    }
  }
}

}  // namespace
}  // namespace fb76
