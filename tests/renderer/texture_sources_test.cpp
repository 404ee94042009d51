// The pattern sources of figures 2-6, measured.
#include "renderer/texture_sources.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "framebuffer/picture_import.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

TEST(FourierSynthesis, SpectrumHasTheSymmetryThatMakesThePatternReal) {
  const Spectrum sp = fourier_spectrum(256, 1976, 1.8);
  const auto at = [&](int kx, int ky) { return static_cast<std::size_t>(((ky % 256) + 256) % 256) * 256 + ((kx % 256) + 256) % 256; };
  for (int ky = 0; ky < 256; ++ky)
    for (int kx = 0; kx < 256; ++kx) {
      ASSERT_EQ(sp.re[at(kx, ky)], sp.re[at(-kx, -ky)]);
      ASSERT_EQ(sp.im[at(kx, ky)], -sp.im[at(-kx, -ky)]);
    }
  EXPECT_EQ(sp.re[0], 0);  // no DC: the pattern's mean is set by the scaling
  std::vector<double> re, im;
  inverse_dft(sp, re, im);
  const double peak = *std::max_element(re.begin(), re.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (double x : im) ASSERT_LT(std::abs(x), 1e-12 * std::abs(peak));
}

TEST(FourierSynthesis, PatternSpreadsOverTheFullRange) {
  const Texture t = fourier_pattern();
  const auto [lo, hi] = std::minmax_element(t.texels().begin(), t.texels().end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 1.0f);
  const double mean = std::accumulate(t.texels().begin(), t.texels().end(), 0.0) / static_cast<double>(t.texels().size());
  double var = 0;
  for (float x : t.texels()) var += (x - mean) * (x - mean);
  EXPECT_GT(std::sqrt(var / static_cast<double>(t.texels().size())), 0.12);  // not a few extremes over a flat grey
}

// Across the wrap, neighbouring texels differ as neighbours inside do: no seam.
TEST(FourierSynthesis, TilesWithoutASeam) {
  const Texture t = fourier_pattern();
  const auto v = [&](int i, int j) { return static_cast<double>(t.texel(i, j)); };
  std::vector<double> inner, wrap;
  for (int j = 0; j < 256; ++j) {
    for (int i = 0; i < 255; ++i) inner.push_back(std::abs(v(i + 1, j) - v(i, j)));
    wrap.push_back(std::abs(v(0, j) - v(255, j)));
    wrap.push_back(std::abs(v(j, 0) - v(j, 255)));
  }
  const auto mean = [](const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); };
  EXPECT_NEAR(mean(wrap) / mean(inner), 1.0, 0.15);
  // And in distribution: the largest gap between the two empirical CDFs (Kolmogorov-Smirnov).
  std::sort(inner.begin(), inner.end());
  std::sort(wrap.begin(), wrap.end());
  double ks = 0;
  for (std::size_t k = 0; k < wrap.size(); ++k) {
    const double f_wrap = static_cast<double>(k + 1) / static_cast<double>(wrap.size());
    const double f_inner = static_cast<double>(std::upper_bound(inner.begin(), inner.end(), wrap[k]) - inner.begin()) / static_cast<double>(inner.size());
    ks = std::max(ks, std::abs(f_wrap - f_inner));
  }
  EXPECT_LT(ks, 0.1);
  // A pattern with a seam fails the same measure: the grid texture, cut off-centre, does.
}

TEST(GridPattern, LinesSitOnThePatchEdgesSoNeighboursMeet) {
  const Texture t = grid_pattern();
  for (int j = 0; j < 256; ++j) {
    EXPECT_LT(t.texel(0, j), 0.3f);    // u = 0
    EXPECT_LT(t.texel(255, j), 0.3f);  // u = 1: the same line, from the other side
    EXPECT_LT(t.texel(j, 0), 0.3f);
  }
  EXPECT_GT(t.texel(16, 16), 0.9f);  // inside a cell
}

TEST(PhotoPattern, ReducesByAveraging) {
  GreyPicture p{4, 2, {0, 1, 0.5f, 0.5f, 1, 0, 0.25f, 0.75f}};  // 4x2: the centred square is columns 1-2
  const Texture t = reduce_picture(p, 1);
  EXPECT_NEAR(t.texel(0, 0), (1 + 0.5 + 0 + 0.25) / 4, 1e-6);
}

TEST(FixturePatterns, AreWhatTheGeneratorsMake) {
  // The committed pictures are the generators' output (8-bit): regenerate with fb76 generate.
  const std::pair<const char*, Texture> made[] = {{"grid", grid_pattern()}, {"sketch", sketch_pattern()},
                                                  {"fourier", fourier_pattern()}, {"checker", checker_pattern()},
                                                  {"zoneplate", zone_plate_pattern()}, {"room", room_environment()}};
  for (const auto& [name, texture] : made) {
    const GreyPicture p = read_grey_picture(test::fixture(std::string("textures/") + name + ".png"));
    ASSERT_EQ(p.width, texture.width()) << name;
    const auto bytes = texture_bytes(texture);
    for (std::size_t k = 0; k < bytes.size(); ++k)
      ASSERT_EQ(std::lround(p.pixels[k] * 255), bytes[k]) << name << " texel " << k;
  }
}

}  // namespace
}  // namespace fb76
