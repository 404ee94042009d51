#include "renderer/texture_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/int_floor.hpp"

namespace fb76 {

const char* filter_name(FilterKind kind) {
  switch (kind) {
    case FilterKind::pyramid: return "pyramid";
    case FilterKind::point: return "point";
    case FilterKind::catmull: return "catmull";
    case FilterKind::oiio_trilinear: return "oiio-trilinear";
    case FilterKind::oiio_aniso: return "oiio-aniso";
  }
  return "?";
}

std::optional<FilterKind> filter_named(const std::string& name) {
  for (FilterKind k : {FilterKind::pyramid, FilterKind::point, FilterKind::catmull, FilterKind::oiio_trilinear,
                       FilterKind::oiio_aniso})
    if (name == filter_name(k)) return k;
  return std::nullopt;
}

namespace {

// A weighting over screen offsets from the pixel centre: the pyramid of base 2x2 pixels,
// 1 - max(|dx|, |dy|), or the box of one pixel.
struct Kernel {
  Real radius;  // in pixels
  bool pyramid;
  Real weight(Real dx, Real dy) const {
    const Real m = std::max(std::abs(dx), std::abs(dy));
    if (pyramid) return std::max(Real(0), 1 - m);
    return m <= radius ? 1 : 0;
  }
};

// What the sums cost. Per lattice texel: its offsets from the centre, the kernel's argument on
// screen, the kernel (one more compare for the pyramid), the zero test; per weighted texel the
// multiply-add and the weight's sum. The sum's set-up (extent, box, determinant, inverse, lattice
// and stride) and its normalization. Per point of the reconstruction: the point, the kernel and
// its test; per weighted point its texel position, the bilinear sample and the sums.
constexpr FloatOps kLatticeTexelOps{.add = 9, .mul = 4};
constexpr FloatOps kWeightedOps{.add = 2, .mul = 1};
constexpr FloatOps kSumSetupOps{.add = 12, .mul = 8, .div = 5, .sqrt = 1};
constexpr FloatOps kNormalizeOps{.add = 1, .div = 1};
constexpr FloatOps kSamplePointOps{.add = 5, .mul = 2, .div = 2};
constexpr FloatOps kWeightedSampleOps = Texture::kBilinearOps + FloatOps{.add = 6, .mul = 5};
constexpr FloatOps kTexelMapOps{.add = 9, .mul = 7};

struct TexelMap {
  Real cs, ct;              // the centre in texel coordinates
  Real j00, j01, j10, j11;  // d(s, t)/d(x, y) in texels per pixel
};

// 8x8 points over the kernel's square, on the bilinear reconstruction. When none of them is
// within half a texel of the texture's edges (most), they are read without wrapping: the same
// numbers, fewer tests.
Real sample_reconstruction(const Texture& t, const TexelMap& m, const Kernel& k, FilterStats& stats) {
  constexpr int n = 8;
  const Real far = k.radius * (1 - Real(1) / n) + Real(1e-6);  // the farthest point's offset, and some rounding
  const Real es = far * (std::abs(m.j00) + std::abs(m.j01)), et = far * (std::abs(m.j10) + std::abs(m.j11));
  const bool inside = t.inside(m.cs - es, m.cs + es, m.ct - et, m.ct + et);
  Real sum = 0, weights = 0;
  std::uint64_t weighted = 0;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      const Real dx = k.radius * (-1 + (2 * a + 1) / Real(n)), dy = k.radius * (-1 + (2 * b + 1) / Real(n));
      const Real w = k.weight(dx, dy);
      if (w <= 0) continue;
      const Real s = m.cs + m.j00 * dx + m.j01 * dy, tt = m.ct + m.j10 * dx + m.j11 * dy;
      sum += w * (inside ? t.bilinear_inside(s, tt) : t.bilinear(s, tt));
      weights += w;
      ++weighted;
    }
  // Counted once for the 64 points: each one's position and weight, each weighted one's sample.
  stats.ops += std::uint64_t{n * n} * (kSamplePointOps + ops::compares(k.pyramid ? 1 : 0)) +
               weighted * kWeightedSampleOps + kNormalizeOps;
  stats.weighted += weighted;
  stats.taps += n * n;
  stats.max_taps = std::max<std::uint64_t>(stats.max_taps, n * n);
  ++stats.magnified;
  return sum / weights;
}

struct ColumnRange {
  int first, last;
};

// The columns i of a row (dt = its centre's offset from the footprint's, in texels) whose
// centres can map within the kernel's square |x|, |y| <= radius on screen, where x and y are
// linear in ds = i + 1/2 - cs. Widened by a column each way: beyond it, x or y exceeds the radius
// by at least a column's change of it, far more than its rounding (a coefficient under 1e-9 a
// column does not narrow the range at all).
ColumnRange columns_under_kernel(Real cs, Real dt, Real i00, Real i01, Real i10, Real i11, Real radius) {
  constexpr Real kLimit = 1e9;  // far beyond any lattice (kMaxTaps points), and an int
  Real lo = -kLimit, hi = kLimit;  // of ds
  const auto narrow = [&](Real slope, Real offset) {
    if (!(std::abs(slope) > 1e-9)) return;
    Real a = (-radius - offset) / slope, b = (radius - offset) / slope;
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a), hi = std::min(hi, b);
  };
  narrow(i00, i01 * dt);
  narrow(i10, i11 * dt);
  if (!(lo <= hi)) return {1, 0};
  // Clamped before it is rounded (for the integer conversion); past the limits, far beyond any
  // lattice, that moves a bound by a column at most.
  return {floor_int(std::clamp(lo + cs - Real(0.5), -kLimit, kLimit)) - 1,
          ceil_int(std::clamp(hi + cs - Real(0.5), -kLimit, kLimit)) + 1};
}

// The texels whose centres fall under the kernel mapped into the texture, each weighted by the
// kernel at its centre's preimage on screen.
Real sum_texels(const Texture& t, const TexelMap& m, const Kernel& k, FilterStats& stats) {
  const Real ex = k.radius * (std::abs(m.j00) + std::abs(m.j01)), ey = k.radius * (std::abs(m.j10) + std::abs(m.j11));
  const Real det = m.j00 * m.j11 - m.j01 * m.j10;
  const Real box = (2 * ex + 1) * (2 * ey + 1);
  stats.ops += kSumSetupOps;
  if (!(box >= kMagnifyTexels) || !(std::abs(det) > 1e-12 * box)) return sample_reconstruction(t, m, k, stats);
  const Real i00 = m.j11 / det, i01 = -m.j01 / det, i10 = -m.j10 / det, i11 = m.j00 / det;
  // Bounded: a footprint reaching far beyond the texture is still summed on at most
  // kMaxTaps lattice points (the lattice wraps or clamps like the texture).
  const int i0 = static_cast<int>(std::floor(m.cs - ex)), i1 = static_cast<int>(std::ceil(m.cs + ex));
  const int j0 = static_cast<int>(std::floor(m.ct - ey)), j1 = static_cast<int>(std::ceil(m.ct + ey));
  int stride = static_cast<int>(std::max<Real>(1, std::floor(std::sqrt(box / kMaxTaps))));
  const auto lattice = [&](int step) {
    return static_cast<std::uint64_t>((i1 - i0) / step + 1) * static_cast<std::uint64_t>((j1 - j0) / step + 1);
  };
  while (lattice(stride) > kMaxTaps) ++stride;
  if (stride > 1) ++stats.strided;
  Real sum = 0, weights = 0;
  const std::uint64_t taps = lattice(stride);
  std::uint64_t weighted = 0;
  for (int j = j0; j <= j1; j += stride) {
    const Real dt = j + Real(0.5) - m.ct;
    const float* row = t.row(j);
    // Only the lattice points of the row where the weight may be positive are weighed (the
    // others add nothing), in the same order: the same sum.
    const ColumnRange columns = columns_under_kernel(m.cs, dt, i00, i01, i10, i11, k.radius);
    const int first = std::max(i0, columns.first), last = std::min(i1, columns.last);
    for (int i = i0 + (first > i0 ? (first - i0 + stride - 1) / stride * stride : 0); i <= last; i += stride) {
      const Real ds = i + Real(0.5) - m.cs;
      const Real w = k.weight(i00 * ds + i01 * dt, i10 * ds + i11 * dt);
      if (w <= 0) continue;
      sum += w * row[t.column(i)];
      weights += w;
      ++weighted;
    }
  }
  stats.weighted += weighted;
  stats.ops += taps * (kLatticeTexelOps + ops::compares(k.pyramid ? 1 : 0)) + weighted * kWeightedOps + kNormalizeOps;
  stats.taps += taps;
  stats.max_taps = std::max(stats.max_taps, taps);
  if (!(weights > 0)) return sample_reconstruction(t, m, k, stats);
  return sum / weights;
}

// Footprints are clamped to four textures' worth of texels per pixel before the sum: beyond that
// every pixel sees the whole texture anyway, and the numbers stay finite.
TexelMap texel_map(const Texture& t, const Footprint& f) {
  const Real w = t.width(), h = t.height(), cap = 4 * std::max(w, h);
  const auto c = [cap](Real x) { return std::clamp(x, -cap, cap); };
  return {f.uv.x * w, f.uv.y * h, c(f.du_dxy.x * w), c(f.du_dxy.y * w), c(f.dv_dxy.x * h), c(f.dv_dxy.y * h)};
}

}  // namespace

Real filter_texture(const Texture& texture, const Footprint& footprint, FilterKind kind, FilterStats& stats) {
  ++stats.lookups;
  if (kind == FilterKind::oiio_trilinear || kind == FilterKind::oiio_aniso)
    throw std::invalid_argument("filter_texture: OpenImageIO's filters are looked up by OiioTextureFilter");
  if (footprint.degenerate) ++stats.degenerate;
  const TexelMap m = texel_map(texture, footprint);
  stats.ops += kTexelMapOps;
  switch (kind) {
    case FilterKind::point:
      ++stats.taps, ++stats.weighted;
      stats.max_taps = std::max<std::uint64_t>(stats.max_taps, 1);
      return texture.texel(static_cast<int>(std::floor(m.cs)), static_cast<int>(std::floor(m.ct)));
    case FilterKind::catmull: return sum_texels(texture, m, Kernel{0.5, false}, stats);
    default: return sum_texels(texture, m, Kernel{1, true}, stats);
  }
}

}  // namespace fb76
