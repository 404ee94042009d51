// The lanes of renderer/texture_reconstruction.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4
// with AVX2; renderer/CMakeLists.txt). tests/renderer/texture_reconstruction_test.cpp compares
// the widths with each other and with the texture's own bilinear reconstruction.
#include "renderer/texture_reconstruction.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"
#include "renderer/texel_wrap.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4);
constexpr int kVectors = 4 / kLanes;  // the four accumulators: two vectors of two lanes, or one of four

// The kernel's weights at screen offsets (dx, dy).
Lanes kernel(const ReconstructionIn& in, Lanes dx, Lanes dy) {
  const Lanes m = max(abs(dx), abs(dy));
  if (in.pyramid) return max(splat(0), 1.0 - m);
  return select(m <= in.radius, splat(1), splat(0));
}

// The bilinear reconstruction at texel positions (s, t), a lane each, none of whose texels wraps:
// Texture::bilinear's numbers (s - 1/2 and t - 1/2 are not negative, so truncation floors them).
// The lanes' truncations, and their texel indices, are found as one vector each.
//
// The four texels of each lane's square: c00 and c10 of its row, c01 and c11 of the next.
struct Squares {
  Lanes c00{}, c10{}, c01{}, c11{};
};

#if defined(__SSE2__)
// A row's two texels read together, and the lanes' pairs sorted into columns with shuffles
// (the vector extension's element access made GCC move each pair through integer registers).
__m128 pair_at(const float* p) { return _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p))); }

#if FB76_LANE_WIDTH == 4
void columns(const float* const (&p)[4], std::size_t offset, Lanes& left, Lanes& right) {
  const __m128 u01 = _mm_unpacklo_ps(pair_at(p[0] + offset), pair_at(p[1] + offset));  // l0 l1 r0 r1
  const __m128 u23 = _mm_unpacklo_ps(pair_at(p[2] + offset), pair_at(p[3] + offset));  // l2 l3 r2 r3
  left = _mm256_cvtps_pd(_mm_movelh_ps(u01, u23));
  right = _mm256_cvtps_pd(_mm_movehl_ps(u23, u01));
}
#else
void columns(const float* const (&p)[2], std::size_t offset, Lanes& left, Lanes& right) {
  const __m128 u01 = _mm_unpacklo_ps(pair_at(p[0] + offset), pair_at(p[1] + offset));  // l0 l1 r0 r1
  left = _mm_cvtps_pd(u01);
  right = _mm_cvtps_pd(_mm_movehl_ps(u01, u01));
}
#endif

Squares squares(const float* const (&p)[kLanes], std::size_t width) {
  Squares q;
  columns(p, 0, q.c00, q.c10);
  columns(p, width, q.c01, q.c11);
  return q;
}
#else
Squares squares(const float* const (&p)[kLanes], std::size_t width) {
  Squares q;
  for (int k = 0; k < kLanes; ++k) q.c00[k] = p[k][0], q.c10[k] = p[k][1], q.c01[k] = p[k][width], q.c11[k] = p[k][width + 1];
  return q;
}
#endif

Lanes bilinear(const ReconstructionIn& in, Lanes s, Lanes t) {
  const Lanes x = s - 0.5, y = t - 0.5;
  const Ints i = __builtin_convertvector(x, Ints), j = __builtin_convertvector(y, Ints);
  const Ints at = j * in.width + i;
  const Lanes fx = widened(i), fy = widened(j);
  const float* p[kLanes];
  for (int k = 0; k < kLanes; ++k) p[k] = in.texels + static_cast<std::size_t>(at[k]);
  const auto [c00, c10, c01, c11] = squares(p, static_cast<std::size_t>(in.width));
  const Lanes ax = x - fx, ay = y - fy;
  return (1.0 - ay) * ((1.0 - ax) * c00 + ax * c10) + ay * ((1.0 - ax) * c01 + ax * c11);
}

// The same where texels may wrap or be clamped (near the texture's edges): Texture::bilinear's
// operations lane by lane, each lane's four texels read by its own wrapped rows and columns.
Lanes bilinear_wrapped(const ReconstructionIn& in, Lanes s, Lanes t) {
  const Lanes x = s - 0.5, y = t - 0.5;
  // Far outside the texture (a huge footprint) the integer conversion must not overflow.
  constexpr double limit = 1e9;
  const auto clamped = [](Lanes v) { return select(v < -limit, splat(-limit), select(limit < v, splat(limit), v)); };
  const Ints i = floors(clamped(x)), j = floors(clamped(y));
  Lanes fx = widened(i), fy = widened(j);
  if (any((abs(x) < limit) == Mask{}) || any((abs(y) < limit) == Mask{}))
    for (int k = 0; k < kLanes; ++k) {
      if (!(std::abs(x[k]) < limit)) fx[k] = std::floor(x[k]);
      if (!(std::abs(y[k]) < limit)) fy[k] = std::floor(y[k]);
    }
  Squares q;
  for (int k = 0; k < kLanes; ++k) {
    const float* row0 = in.texels + std::ptrdiff_t{wrapped(j[k], in.height, in.clamp_t)} * in.width;
    const float* row1 = in.texels + std::ptrdiff_t{wrapped(j[k] + 1, in.height, in.clamp_t)} * in.width;
    const int c0 = wrapped(i[k], in.width, in.clamp_s), c1 = wrapped(i[k] + 1, in.width, in.clamp_s);
    q.c00[k] = row0[c0], q.c10[k] = row0[c1], q.c01[k] = row1[c0], q.c11[k] = row1[c1];
  }
  const Lanes ax = x - fx, ay = y - fy;
  return (1.0 - ay) * ((1.0 - ax) * q.c00 + ax * q.c10) + ay * ((1.0 - ax) * q.c01 + ax * q.c11);
}

constexpr int kPairs = kReconstructionPoints / 2;  // points are taken two by two along each axis

// Accumulator p of the four takes the points (a + p % 2, b + p / 2): lane k of vector v is
// p = v kLanes + k, `across` and `down` from the pair's first column and row.
#if FB76_LANE_WIDTH == 4
constexpr Lanes kAcross[kVectors] = {{0, 1, 0, 1}}, kDown[kVectors] = {{0, 0, 1, 1}};
#else
constexpr Lanes kAcross[kVectors] = {{0, 1}, {0, 1}}, kDown[kVectors] = {{0, 0}, {1, 1}};
#endif

// What a point's offset on screen and texel position owe to its column a alone and to its row b
// alone, for each pair of columns (rows) and each vector: s = cs + j00 dx + j01 dy adds left to
// right, so (cs + j00 dx) comes from the column and j01 dy from the row, and their sum is the
// whole expression's number; t alike.
struct PairTerms {
  Lanes offset, s, t;
};
struct AxisTerms {
  PairTerms by_column[kPairs][kVectors], by_row[kPairs][kVectors];
};

AxisTerms axis_terms(const ReconstructionIn& in) {
  // reconstruction_offset's operations, lane by lane, on the points' whole-number indices.
  const auto offset = [&in](Lanes index) { return in.radius * (-1.0 + (2.0 * index + 1.0) / double(kReconstructionPoints)); };
  AxisTerms out;
  for (int p = 0; p < kPairs; ++p)
    for (int v = 0; v < kVectors; ++v) {
      const Lanes dx = offset(splat(2 * p) + kAcross[v]), dy = offset(splat(2 * p) + kDown[v]);
      out.by_column[p][v] = {dx, in.cs + in.j00 * dx, in.ct + in.j10 * dx};
      out.by_row[p][v] = {dy, in.j01 * dy, in.j11 * dy};
    }
  return out;
}

// The kernel's weight at each point, the accumulators' sums of them and the count of those not
// zero. They depend on the kernel alone (its radius and shape), so each thread keeps those of the
// last kernel it used, worked out in the order the sums take: a scene's footprints of one
// texture all share one kernel.
struct KernelWeights {
  bool filled = false;
  double radius = 0;
  bool pyramid = false;
  Lanes at[kPairs][kPairs][kVectors]{}, sums[kVectors]{};
  Mask weighted{};
};

void fill(KernelWeights& kw, const ReconstructionIn& in, const AxisTerms& terms) {
  kw.filled = true, kw.radius = in.radius, kw.pyramid = in.pyramid, kw.weighted = Mask{};
  for (int v = 0; v < kVectors; ++v) kw.sums[v] = splat(0);
  for (int b = 0; b < kPairs; ++b)
    for (int a = 0; a < kPairs; ++a)
      for (int v = 0; v < kVectors; ++v) {
        const Lanes w = kw.at[b][a][v] = kernel(in, terms.by_column[a][v].offset, terms.by_row[b][v].offset);
        kw.sums[v] += w;
        count(kw.weighted, w > 0);
      }
}

const KernelWeights& kernel_weights(const ReconstructionIn& in, const AxisTerms& terms) {
  constinit thread_local KernelWeights kept{};
  if (!(kept.filled && kept.radius == in.radius && kept.pyramid == in.pyramid)) fill(kept, in, terms);
  return kept;
}

template <bool Inside>
void integrate(const ReconstructionIn& in, ReconstructionSums& out) {
  const AxisTerms terms = axis_terms(in);
  const KernelWeights& weights = kernel_weights(in, terms);
  Lanes sum[kVectors]{};
  for (int b = 0; b < kPairs; ++b)
    for (int a = 0; a < kPairs; ++a)
      for (int v = 0; v < kVectors; ++v) {
        const PairTerms &column = terms.by_column[a][v], &row = terms.by_row[b][v];
        const Lanes s = column.s + row.s, t = column.t + row.t;
        sum[v] += weights.at[b][a][v] * (Inside ? bilinear(in, s, t) : bilinear_wrapped(in, s, t));
      }
  for (int v = 0; v < kVectors; ++v)
    for (int k = 0; k < kLanes; ++k)
      out.sum[v * kLanes + k] = sum[v][k], out.weights[v * kLanes + k] = weights.sums[v][k];
  out.weighted = total(weights.weighted);
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_RECONSTRUCTION_AT_WIDTH_(width) integrate_reconstruction_##width
#define FB76_RECONSTRUCTION_AT_WIDTH(width) FB76_RECONSTRUCTION_AT_WIDTH_(width)

void FB76_RECONSTRUCTION_AT_WIDTH(FB76_LANE_WIDTH)(const ReconstructionIn& in, ReconstructionSums& sums) {
  in.inside ? lanes::integrate<true>(in, sums) : lanes::integrate<false>(in, sums);
}

#if FB76_LANE_WIDTH == 2
#ifndef FB76_HAVE_AVX2_LANES
void integrate_reconstruction_4(const ReconstructionIn& in, ReconstructionSums& sums) {
  integrate_reconstruction_2(in, sums);
}
#endif

void integrate_reconstruction(const ReconstructionIn& in, ReconstructionSums& sums) {
  avx2_lanes_available() ? integrate_reconstruction_4(in, sums) : integrate_reconstruction_2(in, sums);
}
#endif

}  // namespace fb76
