// The texture filter's sums over a footprint's lattice (renderer/texture_filter.cpp) in SIMD
// lanes: each lattice point's weight, the kernel at its preimage on screen, and the weighted sum
// and the sum of weights. The lattice's rows are summed eight side by side, one a lane: row r
// (of j0 + r stride, counted from the first, whether it has points under the kernel or not) in
// accumulator r % 8, its points in order, each accumulator's rows in order. Every lane takes the
// same IEEE operations whatever the width, and the accumulators are the same eight, so the sums
// are bit for bit the same on every machine. Side by side, a row's ends cost no branch of their
// own: its lane weighs nothing once the row has ended, and each vector of a group (the whole
// group at eight lanes) steps until its longest row has.
//
// Compiled three times from renderer/texture_rows.cpp, as renderer/newton_lanes.cpp is (see
// there): two lanes for any x86-64, four with AVX2 (and no FMA), eight with AVX-512, each where
// the processor has it. Only plain data crosses this interface.
#pragma once

#include <cstdint>

namespace fb76 {

// Rows summed side by side: lattice row r in accumulator r % kTextureRowsGroup.
inline constexpr int kTextureRowsGroup = 8;

// A row read in place on the unit lattice is read eight points at a time, up to this many
// texels past its last point: into the texture's next row or past its end, where the texture
// must hold that many more (Texture::kPadding). Every texel that may be read must be a finite
// number: a point past a row's end weighs zero, and zero times it must add nothing.
inline constexpr int kRowReadPast = kTextureRowsGroup - 1;

struct TextureRowsIn {
  // The footprint.
  double cs, ct;                // its centre in texel columns and rows
  double i00, i01, i10, i11;    // screen offsets (x, y) per texel offset (ds, dt)
  double radius;                // the kernel's, in pixels
  bool pyramid;                 // 1 - max(|x|, |y|); else the box max(|x|, |y|) <= radius
  // Its lattice: rows j0, j0 + stride, ... (`rows` of them), columns i0, i0 + stride, ... <= i1.
  int stride, i0, i1, j0, rows;
  // Each lattice row's columns under the kernel (renderer/texture_columns.hpp), first[r] ..
  // last[r], which the lattice's own columns bound; readable to `rows` rounded up to
  // kTextureRowsGroup.
  const int *first, *last;
  // The texture: its texels row by row (and Texture::kPadding more), its size, and whether each
  // way it clamps rather than repeats.
  const float* texels;
  int width, height;
  bool clamp_s, clamp_t;
};

struct TextureSums {
  double sum[kTextureRowsGroup] = {}, weights[kTextureRowsGroup] = {};
  std::uint64_t weighted = 0;  // points whose weight is not zero
  double total() const { return tree(sum); }
  double total_weight() const { return tree(weights); }

 private:
  static double tree(const double (&a)[kTextureRowsGroup]) {
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
};

// Adds the footprint's lattice to `sums`, with the widest build the processor can run.
void add_texture_rows(const TextureRowsIn& in, TextureSums& sums);

// Each build by itself, for the tests (four lanes only where avx2_lanes_available(), eight
// only where avx512_lanes_available(), renderer/lane_builds.hpp).
void add_texture_rows_2(const TextureRowsIn& in, TextureSums& sums);
void add_texture_rows_4(const TextureRowsIn& in, TextureSums& sums);
void add_texture_rows_8(const TextureRowsIn& in, TextureSums& sums);

}  // namespace fb76
