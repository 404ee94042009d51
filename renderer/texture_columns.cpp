// The lanes of renderer/texture_columns.hpp, built once a width (FB76_LANE_WIDTH: 2, 4 with AVX2,
// or 8 with AVX-512; renderer/CMakeLists.txt). tests/renderer/texture_columns_test.cpp compares
// the widths with each other and with the rows one at a time.
#include "renderer/texture_columns.hpp"

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kColumnsGroup % kLanes == 0);

Lanes clamp(Lanes v, double lo, double hi) { return select(v < lo, splat(lo), select(hi < v, splat(hi), v)); }

void store(int* p, Ints v) { __builtin_memcpy(p, &v, sizeof v); }

void columns(const RowColumnsIn& in, int* first, int* last) {
  Lanes lane{};
  for (int k = 0; k < kLanes; ++k) lane[k] = k;
  for (int r = 0; r < in.rows; r += kLanes) {
    const Lanes j = splat(in.j0) + (splat(r) + lane) * in.stride;  // exact: integers
    const Lanes dt = j + 0.5 - in.ct;
    Lanes lo = splat(-kColumnLimit), hi = splat(kColumnLimit);  // of ds
    const auto narrow = [&](const ColumnBand& b) {
      if (!b.narrows) return;
      const Lanes centre = b.centre_per_dt * dt;
      lo = max(lo, centre - b.half), hi = min(hi, centre + b.half);
    };
    narrow(in.x), narrow(in.y);
    const Mask meet = lo <= hi;
    // Clamped before they are rounded (for the integer conversion); past the limits, far beyond
    // any lattice, that moves a bound by a column at most.
    const Ints f = ceilings(clamp(lo + in.cs - 0.5 - kColumnMargin, -kColumnLimit, kColumnLimit));
    const Ints l = floors(clamp(hi + in.cs - 0.5 + kColumnMargin, -kColumnLimit, kColumnLimit));
    const Ints meets = __builtin_convertvector(meet, Ints);  // -1 where the bands meet
    store(first + r, (f & meets) | ((Ints{} + 1) & ~meets));  // else first 1 ...
    store(last + r, l & meets);                              // ... and last 0
  }
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_COLUMNS_AT_WIDTH_(width) columns_under_kernel_##width
#define FB76_COLUMNS_AT_WIDTH(width) FB76_COLUMNS_AT_WIDTH_(width)

void FB76_COLUMNS_AT_WIDTH(FB76_LANE_WIDTH)(const RowColumnsIn& in, int* first, int* last) {
  lanes::columns(in, first, last);
}

#if FB76_LANE_WIDTH == 2
// Where a build was not made, its name stands for the next narrower one.
#ifndef FB76_HAVE_AVX2_LANES
void columns_under_kernel_4(const RowColumnsIn& in, int* first, int* last) { columns_under_kernel_2(in, first, last); }
#endif
#ifndef FB76_HAVE_AVX512_LANES
void columns_under_kernel_8(const RowColumnsIn& in, int* first, int* last) { columns_under_kernel_4(in, first, last); }
#endif

void columns_under_kernel(const RowColumnsIn& in, int* first, int* last) {
  if (avx512_lanes_available()) {
    columns_under_kernel_8(in, first, last);
  } else if (avx2_lanes_available()) {
    columns_under_kernel_4(in, first, last);
  } else {
    columns_under_kernel_2(in, first, last);
  }
}
#endif

}  // namespace fb76
