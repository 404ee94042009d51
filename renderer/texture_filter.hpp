// Filtering a texture over a picture element's footprint (Blinn & Newell 1976, "Texture
// Mapping"): the 2x2-pixel square around the pixel centre is mapped into the texture by the
// footprint's affine map, and the texels inside are weighted by a square pyramid of base 2x2
// pixels distorted to fit, summed and normalized. For comparison: point sampling, and the box
// over one pixel that Catmull's coverage-fraction averaging amounts to.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "renderer/float_ops.hpp"
#include "renderer/texture.hpp"
#include "renderer/texture_footprint.hpp"

namespace fb76 {

enum class FilterKind {
  pyramid,         // Blinn & Newell's distorted square pyramid (the default)
  point,           // the texel under the pixel centre
  catmull,         // Catmull's coverage-fraction averaging (by leaves, band_renderer.cpp); as a filter
                   // of position here, its continuous counterpart: a box over the pixel
  oiio_trilinear,  // OpenImageIO's TextureSystem on a MIP-mapped copy, trilinear
  oiio_aniso,      // ... its anisotropic (elliptical, EWA-style) lookup
};

const char* filter_name(FilterKind kind);
std::optional<FilterKind> filter_named(const std::string& name);
inline constexpr const char* kFilterNames = "pyramid, point, catmull, oiio-trilinear, oiio-aniso";

struct FilterStats {
  std::uint64_t lookups = 0;
  std::uint64_t taps = 0;       // texels (or bilinear samples) weighted
  std::uint64_t max_taps = 0;
  std::uint64_t strided = 0;    // footprints over kMaxTaps texels, summed on a coarser lattice
  std::uint64_t magnified = 0;  // footprints under a few texels, reconstructed bilinearly
  std::uint64_t degenerate = 0; // no footprint (edge-on fragment): bilinear at the centre
  std::uint64_t weighted = 0;   // taps whose weight was not zero (each a multiply-add)
  FloatOps ops;                 // what the lookups computed, footprints included

  FilterStats& operator+=(const FilterStats& o) {
    lookups += o.lookups, taps += o.taps, max_taps = max_taps > o.max_taps ? max_taps : o.max_taps;
    strided += o.strided, magnified += o.magnified, degenerate += o.degenerate, weighted += o.weighted;
    ops += o.ops;
    return *this;
  }
};

// Above this many texels under a footprint's bounding box the sum takes every k-th texel in
// each direction, k the smallest that keeps it at or under this many (silhouettes, grazing
// views): the cost per pixel is bounded.
inline constexpr std::uint64_t kMaxTaps = 4096;
// Under this many texels in the footprint's bounding box the pyramid is integrated at 8x8
// points of the pixel square on the bilinear reconstruction (so magnification is smooth, not one
// texel repeated, and a footprint of a few texels is not judged by a handful of texel centres);
// above it, by the sum over the texels themselves.
inline constexpr Real kMagnifyTexels = 64;

// The filters that fb76 computes itself (pyramid, point, catmull).
Real filter_texture(const Texture& texture, const Footprint& footprint, FilterKind kind, FilterStats& stats);

}  // namespace fb76
