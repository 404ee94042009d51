// Each texture row's columns under the kernel, several rows in lanes
// (renderer/texture_columns.hpp): both widths give the same columns, and each row's are those of
// the bands worked out for that row alone, in plain double, with the library's floor and ceil.
#include "renderer/texture_columns.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "renderer/avx2_lanes.hpp"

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
    out.push_back({centre(rng), centre(rng), column_band(coefficient(), coefficient(), radius),
                   column_band(coefficient(), coefficient(), radius), first_row(rng), stride_of(rng), rows_of(rng)});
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
  first = static_cast<int>(std::floor(std::clamp(lo + in.cs - 0.5, -kColumnLimit, kColumnLimit))) - 1;
  last = static_cast<int>(std::ceil(std::clamp(hi + in.cs - 0.5, -kColumnLimit, kColumnLimit))) + 1;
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

TEST(TextureColumns, BothWidthsGiveTheSameColumns) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  for (const RowColumnsIn& in : cases(7)) {
    std::vector<int> f2 = room(in), l2 = room(in), f4 = room(in), l4 = room(in);
    columns_under_kernel_2(in, f2.data(), l2.data());
    columns_under_kernel_4(in, f4.data(), l4.data());
    for (int k = 0; k < in.rows; ++k) {
      ASSERT_EQ(f2[static_cast<std::size_t>(k)], f4[static_cast<std::size_t>(k)]);
      ASSERT_EQ(l2[static_cast<std::size_t>(k)], l4[static_cast<std::size_t>(k)]);
    }
  }
}

}  // namespace
}  // namespace fb76
