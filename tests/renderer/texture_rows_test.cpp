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

#include "renderer/avx2_lanes.hpp"

namespace fb76 {
namespace {

constexpr int kWidth = 64;

struct Case {
  TextureRowsIn in;
  std::vector<TextureRow> rows;
};

// Random footprints' rows over a random texture: strides 1 to 5, both kernels, both wraps,
// rows inside the texture and rows reaching past either edge.
std::vector<Case> cases(const std::vector<float>& texels, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), coefficient(-0.4, 0.4);
  std::uniform_int_distribution<int> stride_of(1, 5), length(0, 40), start(-30, 90), row_of(0, kWidth - 1);
  std::vector<Case> out;
  for (int k = 0; k < 300; ++k) {
    Case c;
    const int stride = stride_of(rng);
    const bool clamp = unit(rng) < 0.5;
    c.in = TextureRowsIn{kWidth * unit(rng), coefficient(rng), coefficient(rng), coefficient(rng), coefficient(rng),
                         unit(rng) < 0.5 ? 1.0 : 0.5, unit(rng) < 0.5, stride, kWidth, clamp, stride % kWidth};
    for (int r = 0, rows = 1 + length(rng) / 4; r < rows; ++r) {
      const int first = start(rng), last = first + length(rng) * stride / 3;
      const bool walked = first < 0 || last >= kWidth;
      c.rows.push_back({texels.data() + static_cast<std::size_t>(row_of(rng)) * kWidth, 20 * unit(rng) - 10, first,
                        walked ? last : std::min(last, kWidth - 1), walked});
    }
    out.push_back(c);
  }
  return out;
}

std::vector<float> random_texels() {
  std::vector<float> t(kWidth * kWidth);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0, 1);
  for (float& v : t) v = unit(rng);
  return t;
}

bool same_bits(const TextureSums& a, const TextureSums& b) {
  for (int k = 0; k < 4; ++k)
    if (std::memcmp(&a.sum[k], &b.sum[k], sizeof(double)) || std::memcmp(&a.weights[k], &b.weights[k], sizeof(double)))
      return false;
  return a.weighted == b.weighted;
}

TEST(TextureRows, BothWidthsGiveTheSameSumsBitForBit) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  const std::vector<float> texels = random_texels();
  int walked = 0;
  for (const Case& c : cases(texels, 3)) {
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
  const std::vector<float> texels = random_texels();
  for (const Case& c : cases(texels, 7)) {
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
