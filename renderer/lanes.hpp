// FB76_LANE_WIDTH doubles worked on as one (2 unless the file's build says otherwise): GCC's and
// Clang's vector extension, which becomes SSE2 operations on the baseline x86-64, AVX2 ones at
// four lanes and AVX-512 ones at eight where the build enables them. Each lane is computed
// exactly as a double alone would be (the same IEEE operations, one by one). Used by
// renderer/net_projection.cpp, renderer/piece_shape.cpp, renderer/newton_lanes.cpp,
// renderer/texture_rows.cpp, renderer/texture_columns.cpp, renderer/texture_reconstruction.cpp
// and renderer/patch_frames.cpp, whose builds include it at two widths (renderer/newton_lanes.cpp,
// renderer/texture_rows.cpp and renderer/texture_columns.cpp at three).
#pragma once

#include <cstdint>

#ifndef FB76_LANE_WIDTH
#define FB76_LANE_WIDTH 2
#endif

#if FB76_LANE_WIDTH == 8
#include <immintrin.h>
#endif

// A namespace of each width, so that the builds' functions are never taken for one another.
#define FB76_LANES_NAME_(width) lanes_##width
#define FB76_LANES_NAME(width) FB76_LANES_NAME_(width)
namespace fb76::FB76_LANES_NAME(FB76_LANE_WIDTH) {

inline constexpr int kLanes = FB76_LANE_WIDTH;
using Lanes = double __attribute__((vector_size(8 * FB76_LANE_WIDTH)));
// A comparison's answer, lane by lane: all bits set where it holds, none where it does not.
using Mask = std::int64_t __attribute__((vector_size(8 * FB76_LANE_WIDTH)));

// As many 32-bit ints, for indices and whole numbers.
using Ints = std::int32_t __attribute__((vector_size(4 * FB76_LANE_WIDTH)));

inline Lanes splat(double x) { return Lanes{} + x; }

// Ints as doubles, exactly: at eight lanes in one instruction (GCC 12 converts the vector
// extension's eight in two halves).
inline Lanes widened(Ints i) {
#if defined(__AVX512F__) && FB76_LANE_WIDTH == 8
  return reinterpret_cast<Lanes>(_mm512_maskz_cvtepi32_pd(0xff, reinterpret_cast<__m256i>(i)));
#else
  return __builtin_convertvector(i, Lanes);
#endif
}

// Exact floors and ceilings of numbers within an int: the truncation, corrected by one where it
// went the wrong way.
inline Ints floors(Lanes x) {
  const Ints i = __builtin_convertvector(x, Ints);
  return i + __builtin_convertvector(x < widened(i), Ints);  // -1 where x < trunc(x)
}
inline Ints ceilings(Lanes x) {
  const Ints i = __builtin_convertvector(x, Ints);
  return i - __builtin_convertvector(x > widened(i), Ints);
}

#if FB76_LANE_WIDTH == 4
// Lanes 0 and 1 from p, 2 and 3 from q, in two 16-byte loads: numbers that 16-byte stores just
// wrote (as glm's arithmetic on a Vec4 of doubles writes them) are then taken from the stores as
// they wait to reach the cache, where a 32-byte load over two of them waits for both to arrive.
inline Lanes halves(const double* p, const double* q) {
  using Half = double __attribute__((vector_size(16)));
  Half a, b;
  __builtin_memcpy(&a, p, sizeof a);
  __builtin_memcpy(&b, q, sizeof b);
  return __builtin_shufflevector(a, b, 0, 1, 2, 3);
}
#endif

// All the lanes written to p[0 .. kLanes) at once (one unaligned store).
inline void store(double* p, Lanes v) { __builtin_memcpy(p, &v, sizeof v); }

inline Lanes abs(Lanes x) {
  constexpr std::int64_t kMagnitude = ~(std::int64_t{1} << 63);  // every bit but the sign
  return reinterpret_cast<Lanes>(reinterpret_cast<Mask>(x) & kMagnitude);
}

// Where m holds, a; elsewhere b. m must be a comparison's answer (or those combined by & | ~),
// each lane all ones or none, so that AVX's blend, which looks at its sign bit, and AVX-512's,
// which looks at the mask its sign bits make, choose the same in one or two operations. Not a
// tally of count(), whose lanes are counts.
inline Lanes select(Mask m, Lanes a, Lanes b) {
#if defined(__AVX512DQ__) && FB76_LANE_WIDTH == 8
  return reinterpret_cast<Lanes>(_mm512_mask_blend_pd(_mm512_movepi64_mask(reinterpret_cast<__m512i>(m)),
                                                      reinterpret_cast<__m512d>(b), reinterpret_cast<__m512d>(a)));
#elif defined(__AVX__) && FB76_LANE_WIDTH == 4
  return __builtin_ia32_blendvpd256(b, a, reinterpret_cast<Lanes>(m));
#else
  return reinterpret_cast<Lanes>((reinterpret_cast<Mask>(a) & m) | (reinterpret_cast<Mask>(b) & ~m));
#endif
}

// The square root lane by lane, correctly rounded, as std::sqrt's.
inline Lanes sqrt(Lanes x) {
#if defined(__AVX512F__) && FB76_LANE_WIDTH == 8
  // Zero-masked with every lane kept: GCC 12's unmasked form merges into an undefined vector,
  // which -Wmaybe-uninitialized reports.
  return reinterpret_cast<Lanes>(_mm512_maskz_sqrt_pd(0xff, reinterpret_cast<__m512d>(x)));
#elif defined(__AVX__) && FB76_LANE_WIDTH == 4
  return __builtin_ia32_sqrtpd256(x);
#elif defined(__SSE2__) && FB76_LANE_WIDTH == 2
  return __builtin_ia32_sqrtpd(x);
#else
  for (int k = 0; k < kLanes; ++k) x[k] = __builtin_sqrt(x[k]);
  return x;
#endif
}

// std::max(a, b) lane by lane, with its answer where either is not a number: b only if a < b
// (written so that it becomes one maxpd, which answers its second operand unless its first is
// greater; at eight lanes GCC 12 makes a compare and a blend of the expression, so the
// instruction is asked for).
inline Lanes max(Lanes a, Lanes b) {
#if defined(__AVX512F__) && FB76_LANE_WIDTH == 8
  return reinterpret_cast<Lanes>(_mm512_maskz_max_pd(0xff, reinterpret_cast<__m512d>(b), reinterpret_cast<__m512d>(a)));
#else
  return b > a ? b : a;
#endif
}
// std::min(a, b) the same way: b only if b < a (one minpd).
inline Lanes min(Lanes a, Lanes b) {
#if defined(__AVX512F__) && FB76_LANE_WIDTH == 8
  return reinterpret_cast<Lanes>(_mm512_maskz_min_pd(0xff, reinterpret_cast<__m512d>(b), reinterpret_cast<__m512d>(a)));
#else
  return b < a ? b : a;
#endif
}

// Whether m holds in any lane: the lanes' sign bits at once (movmskpd; vpmovq2m at eight lanes),
// where the target has it. As for select(), m must be a comparison's answer, not a tally.
inline bool any(Mask m) {
#if defined(__AVX512DQ__) && FB76_LANE_WIDTH == 8
  return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m)) != 0;
#elif defined(__AVX__) && FB76_LANE_WIDTH == 4
  return __builtin_ia32_movmskpd256(reinterpret_cast<Lanes>(m)) != 0;
#elif defined(__SSE2__) && FB76_LANE_WIDTH == 2
  return __builtin_ia32_movmskpd(reinterpret_cast<Lanes>(m)) != 0;
#else
  std::int64_t bits = 0;
  for (int k = 0; k < kLanes; ++k) bits |= m[k];
  return bits != 0;
#endif
}

// A count of the lanes where masks held, kept lane by lane (a mask lane is -1 where it holds).
inline void count(Mask& tally, Mask m) { tally -= m; }
inline std::uint64_t total(Mask tally) {
  std::int64_t sum = 0;
  for (int k = 0; k < kLanes; ++k) sum += tally[k];
  return static_cast<std::uint64_t>(sum);
}

}  // namespace fb76::FB76_LANES_NAME(FB76_LANE_WIDTH)

namespace fb76 {
namespace lanes = FB76_LANES_NAME(FB76_LANE_WIDTH);
}  // namespace fb76
