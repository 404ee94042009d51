// The lanes of renderer/texture_rows.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). tests/renderer/texture_rows_test.cpp compares the widths.
#include "renderer/texture_rows.hpp"

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4);

// The four accumulators: two vectors of two lanes, or one of four.
constexpr int kVectors = 4 / kLanes;
struct Accumulators {
  Lanes sum[kVectors], weights[kVectors];
  Mask weighted{};
};

// The kernel's weights at screen offsets (x, y): the pyramid's, or the box's of the radius.
template <bool Pyramid>
[[gnu::always_inline]] inline Lanes kernel(const TextureRowsIn& in, Lanes x, Lanes y) {
  const Lanes m = max(abs(x), abs(y));
  if constexpr (Pyramid) {
    return max(splat(0), 1.0 - m);
  } else {
    return select(m <= in.radius, splat(1), splat(0));
  }
}

// The texels of a vector's points, at columns at, at + stride, ... (kLanes of them), by three
// kinds of row. Past the row's last point a lane weighs nothing: what it reads needs only be a
// finite number (zero times it adds nothing), which every texel is.

// A row read in place on the unit lattice: the vector's texels in one load. Past the row's last
// point it reads on, at most kRowReadPast texels, into the next row or the texture's padding.
struct Contiguous {
  const float* texels;
  Lanes operator()(int at) const {
    using Floats = float __attribute__((vector_size(4 * kLanes)));
    Floats f;
    __builtin_memcpy(&f, texels + at, sizeof f);
    return __builtin_convertvector(f, Lanes);
  }
};
static_assert(3 <= kRowReadPast);  // the last of four points

// A row read in place on a coarser lattice: a lane past the last point reads the last one's
// again (the last point is the last lattice column at or before `last`).
class Strided {
 public:
  Strided(const TextureRowsIn& in, const TextureRow& row)
      : in_(in), row_(row), end_(row.first + (row.last - row.first) / in.stride * in.stride) {}
  Lanes operator()(int at) const {
    Lanes t;
    for (int k = 0; k < kLanes; ++k) {
      const int i = at + k * in_.stride;
      t[k] = double(row_.texels[i < end_ ? i : end_]);
    }
    return t;
  }

 private:
  const TextureRowsIn& in_;
  const TextureRow& row_;
  int end_;  // the last point's column
};

// A row that reaches past the texture's edges: its points' columns wrapped or clamped in turn,
// without a division each (asked for in order); past the last point the last one's again.
class Walked {
 public:
  Walked(const TextureRowsIn& in, const TextureRow& row)
      : in_(in), row_(row), i_(row.first), column_(row.first % in.width) {
    if (column_ < 0) column_ += in.width;
  }
  Lanes operator()(int at) {
    Lanes t;
    for (int k = 0; k < kLanes; ++k) t[k] = double(row_.texels[column(at + k * in_.stride)]);
    return t;
  }

 private:
  int column(int i) {
    if (i > row_.last) return taken_;
    taken_ = in_.clamp ? (i_ < 0 ? 0 : i_ >= in_.width ? in_.width - 1 : i_) : column_;
    i_ += in_.stride;
    column_ += in_.step;
    if (column_ >= in_.width) column_ -= in_.width;
    return taken_;
  }
  const TextureRowsIn& in_;
  const TextureRow& row_;
  int i_, column_, taken_ = 0;
};

// A row's points four at a time, point m of the row in accumulator m % 4: lane m % kLanes of
// vector (m % 4) / kLanes. Past the row's last point a lane weighs nothing. One loop, whose
// count alone depends on the row's length: a row's points are few (about ten), and a second
// loop for its last one to three cost more in mispredicted branches than it saved.
template <bool Pyramid, class TexelsOf>
[[gnu::always_inline]] inline void add_row(const TextureRowsIn& in, const TextureRow& row, TexelsOf texels_of,
                                           Accumulators& acc) {
  const Lanes x_dt = splat(in.i01 * row.dt), y_dt = splat(in.i11 * row.dt);
  // The lanes' columns' centres, i + 1/2, as doubles: exact, and stepped exactly.
  Lanes step{};
  for (int k = 0; k < kLanes; ++k) step[k] = double(k) * in.stride;
  Lanes centres[kVectors];
  for (int v = 0; v < kVectors; ++v) centres[v] = splat(row.first + double(v * kLanes) * in.stride + 0.5) + step;
  const double four_points = 4.0 * in.stride, last_centre = row.last + 0.5;
  for (int i = row.first; i <= row.last; i += 4 * in.stride)
    for (int v = 0; v < kVectors; ++v) {
      const Lanes ds = centres[v] - in.cs;
      const Lanes x = in.i00 * ds + x_dt, y = in.i10 * ds + y_dt;
      const Lanes w = select(centres[v] <= last_centre, kernel<Pyramid>(in, x, y), splat(0));
      const Lanes texels = texels_of(i + v * kLanes * in.stride);
      acc.sum[v] += w * texels;
      acc.weights[v] += w;
      count(acc.weighted, w > 0);
      centres[v] += four_points;
    }
}

template <bool Pyramid>
void add_each_row(const TextureRowsIn& in, const TextureRow* rows, int n, Accumulators& acc) {
  for (int r = 0; r < n; ++r) {
    const TextureRow& row = rows[r];
    if (row.walked) {
      add_row<Pyramid>(in, row, Walked(in, row), acc);
    } else if (in.stride == 1) {
      add_row<Pyramid>(in, row, Contiguous{row.texels}, acc);
    } else {
      add_row<Pyramid>(in, row, Strided(in, row), acc);
    }
  }
}

void add_rows(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums) {
  Accumulators acc;
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k) {
      acc.sum[v][k] = sums.sum[v * kLanes + k];
      acc.weights[v][k] = sums.weights[v * kLanes + k];
    }
  if (in.pyramid) {
    add_each_row<true>(in, rows, n, acc);
  } else {
    add_each_row<false>(in, rows, n, acc);
  }
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k) {
      sums.sum[v * kLanes + k] = acc.sum[v][k];
      sums.weights[v * kLanes + k] = acc.weights[v][k];
    }
  sums.weighted += total(acc.weighted);
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_ROWS_AT_WIDTH_(width) add_texture_rows_##width
#define FB76_ROWS_AT_WIDTH(width) FB76_ROWS_AT_WIDTH_(width)

void FB76_ROWS_AT_WIDTH(FB76_LANE_WIDTH)(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums) {
  lanes::add_rows(in, rows, n, sums);
}

#if FB76_LANE_WIDTH == 2
#ifndef FB76_HAVE_AVX2_LANES
void add_texture_rows_4(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums) {
  add_texture_rows_2(in, rows, n, sums);
}
#endif

void add_texture_rows(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums) {
  avx2_lanes_available() ? add_texture_rows_4(in, rows, n, sums) : add_texture_rows_2(in, rows, n, sums);
}
#endif

}  // namespace fb76
