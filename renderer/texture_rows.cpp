// The lanes of renderer/texture_rows.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). tests/renderer/texture_rows_test.cpp compares the widths.
#include "renderer/texture_rows.hpp"

#include "renderer/avx2_lanes.hpp"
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

// The kernel's weights at screen offsets (x, y).
[[gnu::always_inline]] inline Lanes kernel(const TextureRowsIn& in, Lanes x, Lanes y) {
  const Lanes m = max(abs(x), abs(y));
  if (in.pyramid) return max(splat(0), 1.0 - m);
  return select(m <= in.radius, splat(1), splat(0));
}

// The columns a walked row's points read, in turn: wrapped or clamped, without a division each.
class ColumnWalk {
 public:
  ColumnWalk(const TextureRowsIn& in, int first) : in_(in), i_(first), column_(first % in.width) {
    if (column_ < 0) column_ += in.width;
  }
  int next() {
    const int c = in_.clamp ? (i_ < 0 ? 0 : i_ >= in_.width ? in_.width - 1 : i_) : column_;
    i_ += in_.stride;
    column_ += in_.step;
    if (column_ >= in_.width) column_ -= in_.width;
    return c;
  }

 private:
  const TextureRowsIn& in_;
  int i_, column_;
};

// Points i, i + stride, ... of the row, `real` of them (the others weigh zero and read nothing),
// added into an accumulator: texel(i) reads a real point's texel, in order.
template <class TexelOf>
[[gnu::always_inline]] inline void add_points(const TextureRowsIn& in, Lanes columns, Lanes x_dt, Lanes y_dt, int i,
                                              int real, TexelOf& texel, Lanes& sum, Lanes& weights, Mask& weighted) {
  const Lanes ds = columns + 0.5 - in.cs;
  const Lanes x = in.i00 * ds + x_dt, y = in.i10 * ds + y_dt;
  Lanes w = kernel(in, x, y), v{};
  if (real == kLanes) {
    for (int k = 0; k < kLanes; ++k) v[k] = texel(i + k * in.stride);
  } else {
    for (int k = 0; k < kLanes; ++k) {
      if (k < real) {
        v[k] = texel(i + k * in.stride);
      } else {
        w[k] = 0;
      }
    }
  }
  sum += w * v;
  weights += w;
  count(weighted, w > 0);
}

template <class TexelOf>
[[gnu::always_inline]] inline void add_row(const TextureRowsIn& in, const TextureRow& row, TexelOf texel,
                                           Accumulators& acc) {
  const Lanes x_dt = splat(in.i01 * row.dt), y_dt = splat(in.i11 * row.dt);
  Lanes step{};  // the lanes' columns from the first (exact, as doubles)
  for (int k = 0; k < kLanes; ++k) step[k] = double(k) * in.stride;
  int i = row.first;
  // Four points at a time: a pair in each vector of two lanes, or one vector of four.
  for (; row.last - i >= 3 * in.stride; i += 4 * in.stride)
    for (int v = 0; v < kVectors; ++v) {
      const int at = i + v * kLanes * in.stride;
      add_points(in, splat(double(at)) + step, x_dt, y_dt, at, kLanes, texel, acc.sum[v], acc.weights[v], acc.weighted);
    }
  // The last one to three, a pair at a time, in accumulators 0 and 1.
  for (; i <= row.last; i += 2 * in.stride) {
    const int real = row.last - i >= in.stride ? 2 : 1;
    add_points(in, splat(double(i)) + step, x_dt, y_dt, i, real, texel, acc.sum[0], acc.weights[0], acc.weighted);
  }
}

void add_rows(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums) {
  Accumulators acc;
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k) {
      acc.sum[v][k] = sums.sum[v * kLanes + k];
      acc.weights[v][k] = sums.weights[v * kLanes + k];
    }
  for (int r = 0; r < n; ++r) {
    const TextureRow& row = rows[r];
    if (row.walked) {
      ColumnWalk walk(in, row.first);
      auto texel = [&](int) { return double(row.texels[walk.next()]); };
      add_row(in, row, texel, acc);
    } else {
      auto texel = [&](int i) { return double(row.texels[i]); };
      add_row(in, row, texel, acc);
    }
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
