// The texture filter's sums over a footprint's rows (renderer/texture_filter.cpp) in SIMD
// lanes: each lattice point's weight, the kernel at its preimage on screen, and the weighted sum
// and the sum of weights, kept in four accumulators (point m of a row, counted from its first,
// in accumulator m % 4, each accumulator's points in the rows' and the points' order). Every
// lane takes the same IEEE operations whatever the width, and the accumulators are the same
// four, so the sums are bit for bit the same on every machine.
//
// Compiled twice from renderer/texture_rows.cpp, as renderer/newton_lanes.cpp is at its first two
// widths (see there): two lanes for any x86-64, four with AVX2 (and no FMA) where the processor has
// it. Only plain data crosses this interface.
#pragma once

#include <cstdint>

namespace fb76 {

// What is the same for all rows of one footprint.
struct TextureRowsIn {
  double cs;                    // the footprint's centre in texel columns
  double i00, i01, i10, i11;    // screen offsets (x, y) per texel offset (ds, dt)
  double radius;                // the kernel's, in pixels
  bool pyramid;                 // 1 - max(|x|, |y|); else the box max(|x|, |y|) <= radius
  int stride;                   // between lattice points
  int width;                    // the texture's, in texels
  bool clamp;                   // its columns clamp rather than repeat
  int step;                     // stride modulo the width
};

// A row read in place (not walked) on the unit lattice may be read up to this many texels past
// its last point, for whole vectors: into the texture's next row or past its end, where the
// texture must hold that many more (Texture::kPadding). Every texel that may be read must be a
// finite number: a point past a row's end weighs zero, and zero times it must add nothing.
inline constexpr int kRowReadPast = 3;

// One row's lattice points first, first + stride, ... <= last (first <= last). A row not walked
// is read at columns first .. last (and up to kRowReadPast beyond, on the unit lattice); a walked
// row at its columns wrapped or clamped into 0 .. width - 1.
struct TextureRow {
  const float* texels;  // the row's
  double dt;            // its centre's offset from the footprint's, in texels
  int first, last;
  bool walked;          // some point lies beyond the texture's edges: its column is wrapped or clamped
};

struct TextureSums {
  double sum[4] = {}, weights[4] = {};
  std::uint64_t weighted = 0;  // points whose weight is not zero
  double total() const { return (sum[0] + sum[1]) + (sum[2] + sum[3]); }
  double total_weight() const { return (weights[0] + weights[1]) + (weights[2] + weights[3]); }
};

// Adds rows[0 .. n) to `sums`, with the widest build the processor can run.
void add_texture_rows(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums);

// Each build by itself, for the tests (the four lanes only where avx2_lanes_available(),
// renderer/lane_builds.hpp).
void add_texture_rows_2(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums);
void add_texture_rows_4(const TextureRowsIn& in, const TextureRow* rows, int n, TextureSums& sums);

}  // namespace fb76
