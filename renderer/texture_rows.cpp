// The lanes of renderer/texture_rows.hpp, built once a width (FB76_LANE_WIDTH: 2, 4 with AVX2,
// or 8 with AVX-512; renderer/CMakeLists.txt). tests/renderer/texture_rows_test.cpp compares the
// widths with each other and with the points one at a time.
#include "renderer/texture_rows.hpp"

#include <cstddef>
#include <cstdint>

#if FB76_LANE_WIDTH >= 4
#include <immintrin.h>
#endif

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"
#include "renderer/texel_wrap.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4 || kLanes == 8);
static_assert(kTextureRowsGroup % kLanes == 0);

// A group's rows across the lanes: row v kLanes + k of the group in lane k of vector v, which
// is accumulator v kLanes + k.
constexpr int kVectors = kTextureRowsGroup / kLanes;
using Floats = float __attribute__((vector_size(4 * kLanes)));
using Addresses = std::int64_t __attribute__((vector_size(8 * kLanes)));

struct Accumulators {
  Lanes sum[kVectors]{}, weights[kVectors]{};
  Mask weighted{};
};

// One group's rows, lane by lane: the next point's column centre (exact: a whole number and a
// half), the centre a column past the last point's, and the row's share of the points'
// preimages. A lane without a row has no points (its end at its first centre). Each vector
// steps until its own longest row has ended: an accumulator takes only its own row's points, so
// the vectors' order does not change the sums, and narrower builds step no more than they must.
struct Group {
  Lanes centre[kVectors], end[kVectors], x_dt[kVectors], y_dt[kVectors];
  int steps[kVectors]{};  // the most points of a row, a vector
};

// The kernel before its floor of zero: the pyramid's 1 - max(|x|, |y|), or the box's.
template <bool Pyramid>
[[gnu::always_inline]] inline Lanes kernel(const TextureRowsIn& in, Lanes x, Lanes y) {
  const Lanes m = max(abs(x), abs(y));
  if constexpr (Pyramid) {
    return 1.0 - m;
  } else {
    return select(m <= in.radius, splat(1), splat(0));
  }
}

// The next point of each lane's row added, and the lanes stepped on. Past a row's last point
// end - centre is 0 or less (the centres are whole numbers and halves), so the point weighs
// nothing; up to it, at least 1, which no weight exceeds: the weight is the kernel's, floored at
// zero.
template <bool Pyramid>
[[gnu::always_inline]] inline void add_point(const TextureRowsIn& in, Group& g, int v, Lanes texels,
                                             Accumulators& acc) {
  const Lanes ds = g.centre[v] - in.cs;
  const Lanes x = in.i00 * ds + g.x_dt[v], y = in.i10 * ds + g.y_dt[v];
  const Lanes w = max(splat(0), min(kernel<Pyramid>(in, x, y), g.end[v] - g.centre[v]));
  acc.sum[v] += w * texels;
  acc.weights[v] += w;
  count(acc.weighted, w > 0);
  g.centre[v] += double(in.stride);
}

// ---- Groups read in place: the unit lattice, every row with points inside the texture.

// Each row's first point's texel and its count of points (0 where it has none).
struct InPlace {
  const float* first[kTextureRowsGroup];
  std::int32_t points[kTextureRowsGroup];
};

Ints lane_numbers() {
  Ints n{};
  for (int k = 0; k < kLanes; ++k) n[k] = k;
  return n;
}

Ints loaded(const int* p) {
  Ints v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// The group of rows r0 .. r0 + 7 on the unit lattice, in lanes; false (and nothing to use) if
// a row with points reaches past the texture's edges, or lies beyond them.
bool in_place(const TextureRowsIn& in, int r0, Group& g, InPlace& at) {
  const Ints lane = lane_numbers();
  Ints outside{};
  for (int v = 0; v < kVectors; ++v) {
    const Ints r = (r0 + v * kLanes) + lane;
    Ints f = loaded(in.first + r0 + v * kLanes), l = loaded(in.last + r0 + v * kLanes);
    f = f > in.i0 ? f : in.i0;
    l = r < in.rows ? (l < in.i1 ? l : in.i1) : f - 1;
    const Ints has = l >= f;
    const Ints points = has & (l - f + 1);
    const Ints j = in.j0 + r;
    outside |= has & ((f < 0) | (l >= in.width) | (j < 0) | (j >= in.height));
    for (int k = 0; k < kLanes; ++k) g.steps[v] = points[k] > g.steps[v] ? points[k] : g.steps[v];
    const Ints offset = has & (j * in.width + f);
    for (int k = 0; k < kLanes; ++k)
      at.first[v * kLanes + k] = in.texels + offset[k], at.points[v * kLanes + k] = points[k];
    g.centre[v] = widened(f) + 0.5;
    g.end[v] = widened(l) + 1.5;
    const Lanes dt = widened(j) + 0.5 - in.ct;
    g.x_dt[v] = in.i01 * dt, g.y_dt[v] = in.i11 * dt;
  }
  for (int k = 0; k < kLanes; ++k)
    if (outside[k]) return false;
  return true;
}

// An L x L tile of lanes transposed: rows r[0 .. L) become columns.
[[gnu::always_inline]] inline void transpose(Lanes (&r)[kLanes]) {
#if FB76_LANE_WIDTH == 8
  Lanes a[8], b[8];
  for (int i = 0; i < 8; i += 2) {
    a[i] = __builtin_shufflevector(r[i], r[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
    a[i + 1] = __builtin_shufflevector(r[i], r[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  for (int i = 0; i < 8; i += 4)
    for (int j = 0; j < 2; ++j) {
      b[i + j] = __builtin_shufflevector(a[i + j], a[i + j + 2], 0, 1, 8, 9, 4, 5, 12, 13);
      b[i + j + 2] = __builtin_shufflevector(a[i + j], a[i + j + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    }
  for (int j = 0; j < 4; ++j) {
    r[j] = __builtin_shufflevector(b[j], b[j + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    r[j + 4] = __builtin_shufflevector(b[j], b[j + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
#elif FB76_LANE_WIDTH == 4
  const Lanes a0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), a1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const Lanes a2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), a3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(a0, a2, 0, 1, 4, 5), r[2] = __builtin_shufflevector(a0, a2, 2, 3, 6, 7);
  r[1] = __builtin_shufflevector(a1, a3, 0, 1, 4, 5), r[3] = __builtin_shufflevector(a1, a3, 2, 3, 6, 7);
#else
  const Lanes a = r[0], b = r[1];
  r[0] = Lanes{a[0], b[0]}, r[1] = Lanes{a[1], b[1]};
#endif
}

// kLanes texels from p on, as doubles (one conversion of the vector).
[[gnu::always_inline]] inline Lanes texels_from(const float* p) {
  Floats f;
  __builtin_memcpy(&f, p, sizeof f);
#if FB76_LANE_WIDTH == 8
  // GCC 12 converts the vector extension's eight floats in two halves.
  return reinterpret_cast<Lanes>(_mm512_maskz_cvtps_pd(0xff, reinterpret_cast<__m256>(f)));
#else
  return __builtin_convertvector(f, Lanes);
#endif
}

// Points b .. b + 7 of each row of vector v: each row's in one load (a row past its end reads
// on, at most kRowReadPast texels; once a whole block is past it, again from its start), turned
// into vectors of one point of each row, block[m].
constexpr int kBlock = kTextureRowsGroup;
static_assert(kBlock - 1 <= kRowReadPast);
struct Block {
  Lanes at[kBlock];
};

[[gnu::always_inline]] inline Block block_of(const InPlace& rows, int v, int b) {
  Block out;
  for (int part = 0; part < kBlock / kLanes; ++part) {
    Lanes tile[kLanes];
    for (int k = 0; k < kLanes; ++k) {
      const int r = v * kLanes + k;
      tile[k] = texels_from(rows.first[r] + (b < rows.points[r] ? b : 0) + part * kLanes);
    }
    transpose(tile);
    for (int j = 0; j < kLanes; ++j) out.at[part * kLanes + j] = tile[j];
  }
  return out;
}

template <bool Pyramid>
void add_in_place(const TextureRowsIn& in, Group& g, const InPlace& rows, Accumulators& acc) {
  for (int v = 0; v < kVectors; ++v)
    for (int b = 0; b < g.steps[v]; b += kBlock) {
      const Block block = block_of(rows, v, b);
      const int points = g.steps[v] - b < kBlock ? g.steps[v] - b : kBlock;
      for (int m = 0; m < points; ++m) add_point<Pyramid>(in, g, v, block.at[m], acc);
    }
}

// ---- Other groups: a coarser lattice, or rows that reach past the texture's edges or lie
// beyond them. Each lane walks its row: the row's texels, its next point's lattice column and
// that column wrapped or clamped into the texture (without a division each), and its texel read
// by address. Past its last point a lane stays there.

struct Walk {
  Addresses row[kVectors], i[kVectors], column[kVectors];
};

void walked(const TextureRowsIn& in, int r0, Group& g, Walk& walk) {
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k) {
      const int r = r0 + v * kLanes + k;
      if (r >= in.rows) {  // no row: no points, and the texture's first texel read
        g.centre[v][k] = g.end[v][k] = 0.5, g.x_dt[v][k] = g.y_dt[v][k] = 0;
        walk.row[v][k] = reinterpret_cast<std::intptr_t>(in.texels), walk.i[v][k] = walk.column[v][k] = 0;
        continue;
      }
      const int j = in.j0 + r * in.stride;
      const int f = in.first[r] > in.i0 ? in.first[r] : in.i0;
      const int l = in.last[r] < in.i1 ? in.last[r] : in.i1;
      // The first lattice point at or after f (a division only on a coarser lattice).
      const int start = in.stride == 1 ? f : in.i0 + (f > in.i0 ? (f - in.i0 + in.stride - 1) / in.stride * in.stride : 0);
      const bool has = start <= l;
      const int points = has ? (l - start) / in.stride + 1 : 0;
      g.steps[v] = points > g.steps[v] ? points : g.steps[v];
      g.centre[v][k] = start + 0.5, g.end[v][k] = has ? l + 1.5 : start + 0.5;
      const double dt = has ? j + 0.5 - in.ct : 0.0;
      g.x_dt[v][k] = in.i01 * dt, g.y_dt[v][k] = in.i11 * dt;
      const std::ptrdiff_t row = has ? std::ptrdiff_t{wrapped(j, in.height, in.clamp_t)} * in.width : 0;
      walk.row[v][k] = reinterpret_cast<std::intptr_t>(in.texels + row);
      walk.i[v][k] = has ? start : 0;
      walk.column[v][k] = has ? wrapped(start, in.width, in.clamp_s) : 0;
    }
}

// The texels at the lanes' addresses, one gather where the build has it.
[[gnu::always_inline]] inline Lanes texels_at(Addresses at) {
#if FB76_LANE_WIDTH == 8
  const __m256 f = _mm512_mask_i64gather_ps(_mm256_setzero_ps(), 0xff, reinterpret_cast<__m512i>(at), nullptr, 1);
  return reinterpret_cast<Lanes>(_mm512_maskz_cvtps_pd(0xff, f));
#elif FB76_LANE_WIDTH == 4
  const __m128 f = _mm256_mask_i64gather_ps(_mm_setzero_ps(), nullptr, reinterpret_cast<__m256i>(at),
                                            _mm_castsi128_ps(_mm_set1_epi32(-1)), 1);
  return __builtin_convertvector(reinterpret_cast<Floats>(f), Lanes);
#else
  Lanes t{};
  for (int k = 0; k < kLanes; ++k) t[k] = double(*reinterpret_cast<const float*>(at[k]));
  return t;
#endif
}

template <bool Pyramid>
void add_walked(const TextureRowsIn& in, Group& g, Walk& walk, Accumulators& acc) {
  const std::int64_t step = in.stride % in.width, width = in.width, last_column = in.width - 1;
  for (int v = 0; v < kVectors; ++v)
    for (int m = 0; m < g.steps[v]; ++m) {
      const Lanes texels = texels_at(walk.row[v] + walk.column[v] * std::int64_t{sizeof(float)});
      add_point<Pyramid>(in, g, v, texels, acc);
      const Addresses on = g.centre[v] < g.end[v];
      walk.i[v] += on & in.stride;
      if (in.clamp_s) {
        walk.column[v] = walk.i[v] < 0 ? Addresses{} : walk.i[v] > last_column ? last_column : walk.i[v];
      } else {
        walk.column[v] += on & step;
        walk.column[v] -= (walk.column[v] >= width) & width;
      }
    }
}

template <bool Pyramid>
void add_groups(const TextureRowsIn& in, Accumulators& acc) {
  for (int r0 = 0; r0 < in.rows; r0 += kTextureRowsGroup) {
    Group g;
    InPlace rows;
    if (in.stride == 1 && in_place(in, r0, g, rows)) {
      add_in_place<Pyramid>(in, g, rows, acc);
    } else {
      g = Group{};
      Walk walk;
      walked(in, r0, g, walk);
      add_walked<Pyramid>(in, g, walk, acc);
    }
  }
}

void add_rows(const TextureRowsIn& in, TextureSums& sums) {
  Accumulators acc;
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k) {
      acc.sum[v][k] = sums.sum[v * kLanes + k];
      acc.weights[v][k] = sums.weights[v * kLanes + k];
    }
  if (in.pyramid) {
    add_groups<true>(in, acc);
  } else {
    add_groups<false>(in, acc);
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

void FB76_ROWS_AT_WIDTH(FB76_LANE_WIDTH)(const TextureRowsIn& in, TextureSums& sums) { lanes::add_rows(in, sums); }

#if FB76_LANE_WIDTH == 2
// Where a build was not made, its name stands for the next narrower one.
#ifndef FB76_HAVE_AVX2_LANES
void add_texture_rows_4(const TextureRowsIn& in, TextureSums& sums) { add_texture_rows_2(in, sums); }
#endif
#ifndef FB76_HAVE_AVX512_LANES
void add_texture_rows_8(const TextureRowsIn& in, TextureSums& sums) { add_texture_rows_4(in, sums); }
#endif

void add_texture_rows(const TextureRowsIn& in, TextureSums& sums) {
  if (avx512_lanes_available()) {
    add_texture_rows_8(in, sums);
  } else if (avx2_lanes_available()) {
    add_texture_rows_4(in, sums);
  } else {
    add_texture_rows_2(in, sums);
  }
}
#endif

}  // namespace fb76
