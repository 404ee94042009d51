// The columns of a footprint's texture rows that the texture filter sums
// (renderer/texture_filter.cpp), several rows at once in SIMD lanes. On screen the kernel covers
// the square |x|, |y| <= radius about the pixel centre; a texel's offset (ds, dt) from the
// footprint's centre maps to x and y linearly, so on the row at offset dt each of x and y
// bounds ds to a band whose centre moves with dt: ds within `half` of centre_per_dt dt. The row's
// columns are those of both bands, widened by kColumnMargin of a column each way: beyond it, x or
// y exceeds the radius by at least that part of a column's change of it, far more than its
// rounding, so every column left out weighs nothing. A band whose slope in ds is under 1e-9 a
// column does not narrow the range at all.
//
// Compiled three times from renderer/texture_columns.cpp, as renderer/newton_lanes.cpp is (see
// there): two lanes for any x86-64, four with AVX2 (and no FMA), eight with AVX-512. Each lane
// computes exactly what the row alone would (the same IEEE operations; floors and ceilings
// exact), so the columns are the same at every width. Only plain data crosses this interface.
#pragma once

namespace fb76 {

// |slope ds + offset_per_dt dt| <= radius, as a band of ds.
struct ColumnBand {
  bool narrows;
  double centre_per_dt, half;
};

// The band that x = slope ds + offset_per_dt dt (or y) makes within the radius.
inline ColumnBand column_band(double slope, double offset_per_dt, double radius) {
  const double size = slope < 0 ? -slope : slope;
  if (!(size > 1e-9)) return {false, 0, 0};
  return {true, -offset_per_dt / slope, radius / size};
}

struct RowColumnsIn {
  double cs, ct;     // the footprint's centre in texel columns and rows
  ColumnBand x, y;   // the bands of x and of y
  int j0, stride;    // the rows j0, j0 + stride, ...
  int rows;          // how many
};

// Far beyond any lattice (kMaxTaps points), and within an int: the columns are clamped to it.
inline constexpr double kColumnLimit = 1e9;
// How far past a band's edge, in columns, a column is still taken (its weight zero, or within
// rounding of it). The floor less one and the ceiling plus one, as until 2026-12-23, took three
// or four points a row more than weigh anything (a quarter of all the points summed).
inline constexpr double kColumnMargin = 0.25;
// Whole vectors are written: the caller's arrays hold at least `rows` rounded up to this.
inline constexpr int kColumnsGroup = 8;

// For each row k, its texel columns first[k] .. last[k] (first > last where the bands do not
// meet), with the widest build the processor can run. The row's centre is at offset
// dt = (j0 + k stride) + 1/2 - ct from the footprint's.
void columns_under_kernel(const RowColumnsIn& in, int* first, int* last);

// Each build by itself, for the tests (four lanes only where avx2_lanes_available(), eight only
// where avx512_lanes_available(), renderer/lane_builds.hpp).
void columns_under_kernel_2(const RowColumnsIn& in, int* first, int* last);
void columns_under_kernel_4(const RowColumnsIn& in, int* first, int* last);
void columns_under_kernel_8(const RowColumnsIn& in, int* first, int* last);

}  // namespace fb76
