// The texture filters on footprints chosen by the test: normalization, bias, magnification,
// bounds and the wrap modes.
#include "renderer/texture_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

namespace fb76 {
namespace {

Texture constant_texture(float value, WrapMode wrap = WrapMode::repeat) {
  return Texture(256, 256, std::vector<float>(256 * 256, value), wrap);
}

// A ramp in u: texel (i, j) holds u at its centre.
Texture ramp_texture() {
  std::vector<float> t(256 * 256);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i) t[j * 256 + i] = static_cast<float>((i + 0.5) / 256);
  return Texture(256, 256, std::move(t), WrapMode::clamp);
}

// Footprints of every kind: from far under a texel to far over the texture, stretched,
// sheared and turned.
std::vector<Footprint> footprints(std::uint32_t seed, int n, Real centre_margin = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> unit(0, 1), angle(0, 6.2831853);
  std::vector<Footprint> out;
  for (int k = 0; k < n; ++k) {
    const Real scale = std::pow(10.0, -4 + 6 * unit(rng)) / 256;  // 1e-4 to 100 texels per pixel
    const Real stretch = std::pow(10.0, 2 * unit(rng)), a = angle(rng), shear = unit(rng) - 0.5;
    const Vec2 e1 = scale * stretch * Vec2(std::cos(a), std::sin(a)), e2 = scale * Vec2(-std::sin(a) + shear, std::cos(a));
    Footprint f;
    const Real u = unit(rng), v = unit(rng);  // in this order on every compiler
    f.uv = Vec2(centre_margin + (1 - 2 * centre_margin) * u, centre_margin + (1 - 2 * centre_margin) * v);
    f.du_dxy = Vec2(e1.x, e2.x);
    f.dv_dxy = Vec2(e1.y, e2.y);
    out.push_back(f);
  }
  return out;
}

constexpr FilterKind kOwnFilters[] = {FilterKind::pyramid, FilterKind::catmull, FilterKind::point};

TEST(TextureFilter, ConstantTextureGivesTheConstantWhateverTheFootprint) {
  for (WrapMode wrap : {WrapMode::repeat, WrapMode::clamp}) {
    const Texture t = constant_texture(0.6180339f, wrap);
    for (FilterKind kind : kOwnFilters) {
      FilterStats stats;
      for (const Footprint& f : footprints(7, 3000)) {
        const Real r = filter_texture(t, f, kind, stats);
        ASSERT_NEAR(r, 0.6180339, 0.5 / 65535) << filter_name(kind);  // within half a 16-bit step
      }
      EXPECT_LE(stats.max_taps, kMaxTaps);
    }
  }
}

TEST(TextureFilter, RampInUIsReproducedWithoutBias) {
  const Texture t = ramp_texture();
  for (FilterKind kind : {FilterKind::pyramid, FilterKind::catmull}) {
    FilterStats stats;
    double sum = 0, worst = 0;
    int n = 0;
    // Footprints wholly inside the texture (no clamping at the edges), up to ~20 texels wide.
    for (Footprint f : footprints(11, 5000, 0.2)) {
      const Real reach = 2 * 256 * (std::abs(f.du_dxy.x) + std::abs(f.du_dxy.y));
      if (reach > 40) continue;
      const double error = filter_texture(t, f, kind, stats) - f.uv.x;
      sum += error, worst = std::max(worst, std::abs(error)), ++n;
    }
    ASSERT_GT(n, 2000);
    EXPECT_LT(std::abs(sum / n), 2e-4) << filter_name(kind) << " mean error";
    EXPECT_LT(worst, 0.02) << filter_name(kind);
  }
}

TEST(TextureFilter, MagnificationReconstructsBilinearlyNotOneTexel) {
  // Two texels, black and white side by side; a tiny footprint between their centres.
  std::vector<float> t(256 * 256, 0);
  for (int j = 0; j < 256; ++j) t[j * 256 + 129] = 1;
  const Texture tex(256, 256, std::move(t), WrapMode::clamp);
  FilterStats stats;
  Footprint f;
  f.du_dxy = Vec2(1e-5, 0);
  f.dv_dxy = Vec2(0, 1e-5);
  f.uv = Vec2((128.5 + 0.25) / 256, 0.5);
  EXPECT_NEAR(filter_texture(tex, f, FilterKind::pyramid, stats), 0.25, 1e-3);
  f.uv = Vec2((128.5 + 0.75) / 256, 0.5);
  EXPECT_NEAR(filter_texture(tex, f, FilterKind::pyramid, stats), 0.75, 1e-3);
  EXPECT_EQ(stats.magnified, 2u);
  EXPECT_EQ(filter_texture(tex, f, FilterKind::point, stats), 1.0f);  // point sampling does not
}

TEST(TextureFilter, PyramidWeightsTheFootprintAsTheTestComputesIt) {
  // A footprint of exactly 8 texels per pixel, axis-aligned: the sum over the 16x16-texel
  // square of 1 - max(|dx|, |dy|) weights, computed here directly.
  std::vector<float> t(256 * 256);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(0, 1);
  for (float& x : t) x = unit(rng);
  const Texture tex(256, 256, t, WrapMode::repeat);
  Footprint f;
  f.uv = Vec2(100.0 / 256, 60.0 / 256);
  f.du_dxy = Vec2(8.0 / 256, 0);
  f.dv_dxy = Vec2(0, 8.0 / 256);
  double sum = 0, weights = 0;
  for (int j = 44; j < 76; ++j)
    for (int i = 84; i < 116; ++i) {
      const double dx = (i + 0.5 - 100) / 8, dy = (j + 0.5 - 60) / 8;
      const double w = std::max(0.0, 1 - std::max(std::abs(dx), std::abs(dy)));
      sum += w * t[j * 256 + i], weights += w;
    }
  FilterStats stats;
  EXPECT_NEAR(filter_texture(tex, f, FilterKind::pyramid, stats), sum / weights, 1e-9);
}

Texture random_texture(std::uint32_t seed, WrapMode wrap) {
  std::vector<float> t(256 * 256);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  for (float& x : t) x = unit(rng);
  return Texture(256, 256, std::move(t), wrap);
}

// A sheared, turned footprint of `texels` texels per pixel across, centred anywhere (at the
// edges too, where the sum wraps or clamps).
Footprint sheared_footprint(std::mt19937& rng, Real texels) {
  std::uniform_real_distribution<Real> unit(0, 1), angle(0, 6.2831853);
  const Real a = angle(rng), shear = unit(rng) - 0.5, stretch = 1 + unit(rng);
  const Real scale = texels / 256;
  Footprint f;
  const Real u = unit(rng), v = unit(rng);
  f.uv = Vec2(u, v);
  f.du_dxy = scale * Vec2(stretch * std::cos(a), -std::sin(a) + shear);
  f.dv_dxy = scale * Vec2(stretch * std::sin(a), std::cos(a));
  return f;
}

// The filter's sum against the definition, computed here over every texel whose centre may
// fall under the kernel: its preimage on screen through the inverse of the footprint's map,
// the kernel's weight there, the texel wrapped or clamped by the test's own arithmetic.
Real definition_sum(std::span<const float> texels, WrapMode wrap, const Footprint& f, bool pyramid) {
  const Real cs = f.uv.x * 256, ct = f.uv.y * 256;
  const Real j00 = f.du_dxy.x * 256, j01 = f.du_dxy.y * 256, j10 = f.dv_dxy.x * 256, j11 = f.dv_dxy.y * 256;
  const Real det = j00 * j11 - j01 * j10;
  const int reach = static_cast<int>(std::abs(j00) + std::abs(j01) + std::abs(j10) + std::abs(j11)) + 2;
  const auto index = [wrap](int i) {
    return wrap == WrapMode::clamp ? std::clamp(i, 0, 255) : ((i % 256) + 256) % 256;
  };
  double sum = 0, weights = 0;
  for (int j = static_cast<int>(ct) - reach; j <= static_cast<int>(ct) + reach; ++j)
    for (int i = static_cast<int>(cs) - reach; i <= static_cast<int>(cs) + reach; ++i) {
      const double ds = i + 0.5 - cs, dt = j + 0.5 - ct;
      const double x = (j11 * ds - j01 * dt) / det, y = (-j10 * ds + j00 * dt) / det;
      const double m = std::max(std::abs(x), std::abs(y));
      const double w = pyramid ? std::max(0.0, 1 - m) : (m <= 0.5 ? 1.0 : 0.0);
      sum += w * texels[index(j) * 256 + index(i)], weights += w;
    }
  return sum / weights;
}

TEST(TextureFilter, SumsAreTheDefinitionsOverShearedFootprintsAndAcrossTheEdges) {
  for (WrapMode wrap : {WrapMode::repeat, WrapMode::clamp}) {
    const Texture t = random_texture(5, wrap);
    std::mt19937 rng(17);
    std::uniform_real_distribution<Real> across(4, 9);  // on one lattice: under kMaxTaps texels
    for (FilterKind kind : {FilterKind::pyramid, FilterKind::catmull}) {
      FilterStats stats;
      for (int k = 0; k < 400; ++k) {
        // The box kernel is half the pyramid's size: twice the texels keep it off the
        // reconstruction (under 64 texels).
        const Real size = across(rng) * (kind == FilterKind::catmull ? 2 : 1);  // drawn before the footprint's own
        const Footprint f = sheared_footprint(rng, size);
        const Real expected = definition_sum(t.texels(), wrap, f, kind == FilterKind::pyramid);
        ASSERT_NEAR(filter_texture(t, f, kind, stats), expected, 1e-12) << filter_name(kind) << " footprint " << k;
      }
      EXPECT_EQ(stats.magnified, 0u) << filter_name(kind);
      EXPECT_EQ(stats.strided, 0u) << filter_name(kind);
    }
  }
}

// Rows and columns past the edges of a repeating texture are walked (wrapped) rather than
// read in place: a footprint a whole texture away, where every one of them is, must give the
// same sum bit for bit, on the texel lattice and on a coarser one. (Centres of a few binary
// digits keep every offset exact both ways.)
TEST(TextureFilter, AWholeTextureAwayInARepeatingTextureIsTheSameSum) {
  const Texture t = random_texture(9, WrapMode::repeat);
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> sixteenths(0, 256 * 16 - 1);
  for (Real texels : {5.0, 9.0, 150.0}) {
    FilterStats stats;
    for (int k = 0; k < 200; ++k) {
      Footprint f = sheared_footprint(rng, texels);
      f.uv.x = sixteenths(rng) / Real(256 * 16), f.uv.y = sixteenths(rng) / Real(256 * 16);
      const Real here = filter_texture(t, f, FilterKind::pyramid, stats);
      for (const Vec2 away : {Vec2(1, 0), Vec2(0, -1), Vec2(-1, 2)}) {
        Footprint g = f;
        g.uv += away;
        ASSERT_EQ(filter_texture(t, g, FilterKind::pyramid, stats), here) << texels << " texels, footprint " << k;
      }
    }
    EXPECT_EQ(stats.strided > 0, texels > 100) << texels;
  }
}

TEST(TextureFilter, DegenerateAndEnormousFootprintsStayFiniteAndBounded) {
  const Texture t = ramp_texture();
  FilterStats stats;
  Footprint f;
  f.uv = Vec2(0.3, 0.4);
  f.degenerate = true;
  f.du_dxy = f.dv_dxy = Vec2(0);
  EXPECT_NEAR(filter_texture(t, f, FilterKind::pyramid, stats), 0.3, 1e-3);  // reconstructs at the centre
  f.degenerate = false;
  f.du_dxy = Vec2(1e30, -1e29);
  f.dv_dxy = Vec2(3e30, 1e30);
  const Real huge = filter_texture(t, f, FilterKind::pyramid, stats);
  EXPECT_TRUE(std::isfinite(huge));
  EXPECT_GE(huge, 0);
  EXPECT_LE(huge, 1);
  f.du_dxy = Vec2(1, 1e-300);  // a line, not an area
  f.dv_dxy = Vec2(1, 1e-300);
  EXPECT_TRUE(std::isfinite(filter_texture(t, f, FilterKind::pyramid, stats)));
  EXPECT_LE(stats.max_taps, kMaxTaps);
}

TEST(TextureFilter, WrapModes) {
  std::vector<float> t(4 * 4, 0);
  t[0] = 1;  // texel (0, 0)
  const Texture repeat(4, 4, t, WrapMode::repeat), clamp(4, 4, t, WrapMode::clamp);
  EXPECT_EQ(repeat.texel(4, 4), 1);
  EXPECT_EQ(repeat.texel(-4, 0), 1);
  EXPECT_EQ(clamp.texel(-5, -1), 1);
  EXPECT_EQ(clamp.texel(4, 4), 0);
  // Bilinear half way across the wrap of a repeating texture mixes texel 3 and texel 0.
  EXPECT_NEAR(repeat.bilinear(0.0, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(clamp.bilinear(0.0, 0.5), 1.0, 1e-12);
}

// The magnified footprints' fast path reads texels in place where none wraps or is clamped:
// the same numbers as the general reconstruction, which wraps. A footprint a whole texture
// away reads every texel wrapped; with centres and derivatives of a few binary digits every
// sample point lands a whole texture away exactly, so the two must agree bit for bit.
TEST(TextureFilter, MagnifiedInPlaceIsTheWrappedReconstruction) {
  const Texture t = random_texture(13, WrapMode::repeat);
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> sixteenths(8 * 16, 248 * 16), eighths(-6, 6);
  FilterStats stats;
  for (int k = 0; k < 500; ++k) {
    Footprint f;
    // One by one, in this order on every compiler (a call's arguments have none).
    f.uv.x = sixteenths(rng) / Real(256 * 16), f.uv.y = sixteenths(rng) / Real(256 * 16);
    f.du_dxy.x = eighths(rng) / Real(8 * 256), f.du_dxy.y = eighths(rng) / Real(8 * 256);  // under a texel a pixel
    f.dv_dxy.x = eighths(rng) / Real(8 * 256), f.dv_dxy.y = eighths(rng) / Real(8 * 256);
    if (f.du_dxy.x * f.dv_dxy.y - f.du_dxy.y * f.dv_dxy.x == 0) f.du_dxy.x = f.dv_dxy.y = Real(1) / 256;
    Footprint away = f;
    away.uv += Vec2(1, 1);
    ASSERT_EQ(filter_texture(t, f, FilterKind::pyramid, stats), filter_texture(t, away, FilterKind::pyramid, stats))
        << "footprint " << k;
  }
  EXPECT_EQ(stats.magnified, 1000u);
}

// Which boxes are inside: the reconstruction at their edges reads no wrapped or clamped texel.
TEST(TextureFilter, InsideIsWhereNoTexelWraps) {
  constexpr int kW = 7, kH = 5;
  const Texture repeat(kW, kH, std::vector<float>(kW * kH, 0.5f), WrapMode::repeat);
  EXPECT_TRUE(repeat.inside(0.5, kW - 0.5000001, 0.5, kH - 0.5000001));
  EXPECT_FALSE(repeat.inside(0.4999999, 1, 1, 1));      // would read column -1, wrapped
  EXPECT_FALSE(repeat.inside(1, kW - 0.5, 1, 1));       // would read column W
  EXPECT_FALSE(repeat.inside(1, 1, 1, kH - 0.4999999));  // would read row H
}

// The sums add a zero weight's texel too: a texture's texels must all be finite.
TEST(TextureFilter, ATextureOfANotFiniteTexelIsRefused) {
  EXPECT_THROW(Texture(2, 1, {0.5f, std::nanf("")}), std::invalid_argument);
  EXPECT_THROW(Texture(2, 1, {INFINITY, 0.5f}), std::invalid_argument);
  EXPECT_NO_THROW(Texture(2, 1, {0.0f, 1.0f}));
}

TEST(TextureFilter, NamesAndTheirList) {
  for (const char* name : {"pyramid", "point", "catmull", "oiio-trilinear", "oiio-aniso"})
    EXPECT_EQ(filter_name(*filter_named(name)), std::string(name));
  EXPECT_FALSE(filter_named("mipmap"));
}

}  // namespace
}  // namespace fb76
