// The texture filter's row sums in lanes (renderer/texture_rows.hpp): both widths give the same
// sums bit for bit, on rows read in place and on rows walked past the texture's edges; and each
// accumulator holds its points' weighted texels, added in order.
#include "renderer/texture_rows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "renderer/lane_builds.hpp"

namespace fb76 {
namespace {

constexpr int kWidth = 64;

struct Case {
  TextureRowsIn in;
  std::vector<TextureRow> rows;
  // Each row's texels on their own, just as many as the row may read: a read past them is a
  // read out of bounds, which the address sanitizer (CI) reports.
  std::vector<std::vector<float>> texels;
};

// A row's texels: random, as many as it may read (renderer/texture_rows.hpp): a walked row's
// whole width, a row read in place up to its last point and, on the unit lattice, kRowReadPast
// more.
std::vector<float> row_texels(std::mt19937& rng, std::size_t size) {
  std::uniform_real_distribution<float> unit(0, 1);
  std::vector<float> t(size);
  for (float& v : t) v = unit(rng);
  return t;
}

// Random footprints' rows over a random texture: strides 1 to 5, both kernels, both wraps,
// rows inside the texture and rows reaching past either edge.
std::vector<Case> cases(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), coefficient(-0.4, 0.4);
  std::uniform_int_distribution<int> stride_of(1, 5), length(0, 40), start(-30, 90);
  std::vector<Case> out;
  out.reserve(300);
  for (int k = 0; k < 300; ++k) {
    Case& c = out.emplace_back();
    const int stride = stride_of(rng);
    const bool clamp = unit(rng) < 0.5;
    c.in = TextureRowsIn{kWidth * unit(rng), coefficient(rng), coefficient(rng), coefficient(rng), coefficient(rng),
                         unit(rng) < 0.5 ? 1.0 : 0.5, unit(rng) < 0.5, stride, kWidth, clamp, stride % kWidth};
    const int rows = 1 + length(rng) / 4;
    c.texels.reserve(static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
      const int first = start(rng), proposed_last = first + length(rng) * stride / 3;
      const bool walked = first < 0 || proposed_last >= kWidth;
      const int last = walked ? proposed_last : std::min(proposed_last, kWidth - 1);
      const int readable = walked ? kWidth : last + 1 + (stride == 1 ? kRowReadPast : 0);
      c.texels.push_back(row_texels(rng, static_cast<std::size_t>(readable)));
      c.rows.push_back({c.texels.back().data(), 20 * unit(rng) - 10, first, last, walked});
    }
  }
  return out;
}

bool same_bits(const TextureSums& a, const TextureSums& b) {
  for (int k = 0; k < 4; ++k)
    if (std::memcmp(&a.sum[k], &b.sum[k], sizeof(double)) || std::memcmp(&a.weights[k], &b.weights[k], sizeof(double)))
      return false;
  return a.weighted == b.weighted;
}

TEST(TextureRows, BothWidthsGiveTheSameSumsBitForBit) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  int walked = 0;
  for (const Case& c : cases(3)) {
    TextureSums two, four;
    add_texture_rows_2(c.in, c.rows.data(), static_cast<int>(c.rows.size()), two);
    add_texture_rows_4(c.in, c.rows.data(), static_cast<int>(c.rows.size()), four);
    ASSERT_TRUE(same_bits(two, four));
    for (const TextureRow& r : c.rows) walked += r.walked;
  }
  EXPECT_GT(walked, 100);
}

// Point by point, in plain double: each point's preimage, the kernel, the texel wrapped or
// clamped by the test's own arithmetic; point m of a row into accumulator m % 4, in order. The
// sums are those bit for bit.
TEST(TextureRows, EachAccumulatorIsItsPointsWeightedByTheKernelInOrder) {
  for (const Case& c : cases(7)) {
    TextureSums expected;
    for (const TextureRow& r : c.rows)
      for (int i = r.first, m = 0; i <= r.last; i += c.in.stride, ++m) {
        const double ds = i + 0.5 - c.in.cs;
        const double x = c.in.i00 * ds + c.in.i01 * r.dt, y = c.in.i10 * ds + c.in.i11 * r.dt;
        const double d = std::max(std::abs(x), std::abs(y));
        const double w = c.in.pyramid ? std::max(0.0, 1 - d) : (d <= c.in.radius ? 1.0 : 0.0);
        const int column = c.in.clamp ? std::clamp(i, 0, kWidth - 1) : ((i % kWidth) + kWidth) % kWidth;
        expected.sum[m % 4] += w * r.texels[column], expected.weights[m % 4] += w, expected.weighted += w > 0;
      }
    TextureSums lanes;
    add_texture_rows(c.in, c.rows.data(), static_cast<int>(c.rows.size()), lanes);
    ASSERT_TRUE(same_bits(lanes, expected)) << lanes.total() << " against " << expected.total();
  }
}

}  // namespace
}  // namespace fb76
