// The texture filter's integral of a small footprint (renderer/texture_filter.cpp) in SIMD
// lanes: the kernel over its square on screen, at 8x8 points, on the texture's bilinear
// reconstruction (Texture::bilinear's numbers). Where no point's four texels wrap or are clamped
// (Texture::inside, most footprints) they are read in place, a row's two at once; near the
// texture's edges each lane wraps or clamps its own. The weighted sum and the sum of weights are
// kept in four accumulators: a point of an even row in accumulator 0 or 1, of an odd row in 2 or
// 3, by its column's parity; each accumulator adds its points in the same order at either width,
// so the sums are bit for bit the same on every machine.
//
// Compiled twice from renderer/texture_reconstruction.cpp, as renderer/newton_lanes.cpp is at its
// first two widths (see there): two lanes for any x86-64, four with AVX2 (and no FMA). Only plain
// data crosses this interface.
#pragma once

#include <cstdint>

namespace fb76 {

inline constexpr int kReconstructionPoints = 8;  // each way

struct ReconstructionIn {
  const float* texels;     // the texture's, row by row
  int width, height;       // in texels
  bool clamp_s, clamp_t;   // each way whether the texture clamps rather than repeats
  bool inside;             // no point's texels wrap or are clamped (Texture::inside): read in place
  double cs, ct;           // the footprint's centre in texel coordinates
  double j00, j01, j10, j11;  // d(s, t)/d(x, y) in texels per pixel
  double radius;           // the kernel's, in pixels
  bool pyramid;            // 1 - max(|x|, |y|); else the box max(|x|, |y|) <= radius
};

struct ReconstructionSums {
  double sum[4] = {}, weights[4] = {};
  std::uint64_t weighted = 0;  // points whose weight is not zero
  double total() const { return (sum[0] + sum[1]) + (sum[2] + sum[3]); }
  double total_weight() const { return (weights[0] + weights[1]) + (weights[2] + weights[3]); }
};

// Point (a, b) of the 8x8, a across and b down, at this offset from the centre on screen, in
// pixels: the middles of an 8x8 division of the kernel's square.
inline double reconstruction_offset(double radius, int a) {
  return radius * (-1 + (2 * a + 1) / double(kReconstructionPoints));
}

// The sums over the 64 points, with the widest build the processor can run.
void integrate_reconstruction(const ReconstructionIn& in, ReconstructionSums& sums);

// Each build by itself, for the tests (the four lanes only where avx2_lanes_available(),
// renderer/lane_builds.hpp).
void integrate_reconstruction_2(const ReconstructionIn& in, ReconstructionSums& sums);
void integrate_reconstruction_4(const ReconstructionIn& in, ReconstructionSums& sums);

}  // namespace fb76
