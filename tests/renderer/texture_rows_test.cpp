// The texture filter's sums over a footprint's lattice in lanes (renderer/texture_rows.hpp):
// every width gives the same sums bit for bit, on rows read in place and on rows walked past the
// texture's edges; and each accumulator holds its rows' points' weighted texels, added in order.
#include "renderer/texture_rows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "renderer/lane_builds.hpp"
#include "renderer/texture.hpp"

namespace fb76 {
namespace {

struct Case {
  TextureRowsIn in;
  std::vector<int> first, last;
  // The texture's texels and as many more as a row may read past its end, just as many: a load
  // past them is a read out of bounds, which the address sanitizer (CI) reports.
  std::unique_ptr<float[]> texels;
  bool inside = false;  // on the unit lattice, every row inside the texture
};

// Random footprints over random textures of 1 to 64 texels a side and texels of either sign:
// strides 1 to 5 and, a few, beyond the width; both kernels, both wraps each way, lattices
// inside the texture (read in place) and reaching past any edge, rows with no points among them,
// and columns past the lattice's last row left as a sum before them left them.
std::vector<Case> cases(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), coefficient(-0.4, 0.4), texel(-1, 1);
  std::uniform_int_distribution<int> size_of(1, 64), stride_of(1, 5), length(0, 40), rows_of(1, 30);
  std::uniform_int_distribution<int> junk(-1000000000, 1000000000);
  std::vector<Case> out(400);
  for (Case& c : out) {
    const int width = size_of(rng), height = size_of(rng);
    const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    static_assert(kRowReadPast <= Texture::kPadding);
    c.texels = std::make_unique<float[]>(texels + kRowReadPast);
    for (std::size_t k = 0; k < texels; ++k) c.texels[k] = static_cast<float>(texel(rng));
    c.inside = unit(rng) < 0.5;
    const int stride = c.inside ? 1 : unit(rng) < 0.1 ? width + stride_of(rng) : stride_of(rng);
    int rows = rows_of(rng), i0, i1, j0;
    if (c.inside) {
      rows = std::min(rows, height);
      j0 = std::uniform_int_distribution<int>(0, height - rows)(rng);
      i0 = std::uniform_int_distribution<int>(0, width - 1)(rng);
      i1 = std::uniform_int_distribution<int>(i0, width - 1)(rng);
    } else {
      j0 = std::uniform_int_distribution<int>(-2 * height, 2 * height)(rng);
      i0 = std::uniform_int_distribution<int>(-2 * width, 2 * width)(rng);
      i1 = i0 + length(rng) * stride;
    }
    c.first.resize(static_cast<std::size_t>(rows + kTextureRowsGroup));
    c.last.resize(c.first.size());
    for (std::size_t r = 0; r < c.first.size(); ++r) c.first[r] = junk(rng), c.last[r] = junk(rng);
    for (int r = 0; r < rows; ++r) {
      // Some rows wider than the lattice, some within it, some empty.
      const int f = i0 + std::uniform_int_distribution<int>(-3, std::max(0, i1 - i0))(rng);
      c.first[static_cast<std::size_t>(r)] = f;
      c.last[static_cast<std::size_t>(r)] = f + std::uniform_int_distribution<int>(-2, i1 - i0 + 3)(rng);
    }
    const double cs = (i0 + i1) / 2.0 + unit(rng), ct = j0 + rows * stride / 2.0 + unit(rng);
    c.in = TextureRowsIn{.cs = cs, .ct = ct, .i00 = coefficient(rng), .i01 = coefficient(rng),
                         .i10 = coefficient(rng), .i11 = coefficient(rng),
                         .radius = unit(rng) < 0.5 ? 1.0 : 0.5, .pyramid = unit(rng) < 0.5,
                         .stride = stride, .i0 = i0, .i1 = i1, .j0 = j0, .rows = rows,
                         .first = c.first.data(), .last = c.last.data(),
                         .texels = c.texels.get(), .width = width, .height = height,
                         .clamp_s = unit(rng) < 0.5, .clamp_t = unit(rng) < 0.5};
  }
  return out;
}

bool same_bits(const TextureSums& a, const TextureSums& b) {
  for (int k = 0; k < kTextureRowsGroup; ++k)
    if (std::memcmp(&a.sum[k], &b.sum[k], sizeof(double)) || std::memcmp(&a.weights[k], &b.weights[k], sizeof(double)))
      return false;
  return a.weighted == b.weighted;
}

TEST(TextureRows, EveryWidthGivesTheSameSumsBitForBit) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  const bool eight = avx512_lanes_available();
  int inside = 0, weighted = 0;
  for (const Case& c : cases(3)) {
    TextureSums two, four, widest;
    add_texture_rows_2(c.in, two);
    add_texture_rows_4(c.in, four);
    ASSERT_TRUE(same_bits(two, four));
    if (eight) {
      add_texture_rows_8(c.in, widest);
      ASSERT_TRUE(same_bits(two, widest));
    }
    inside += c.inside;
    weighted += two.weighted > 0;
  }
  EXPECT_GT(inside, 150);
  EXPECT_GT(weighted, 200);
}

int wrapped(int i, int n, bool clamp) { return clamp ? std::clamp(i, 0, n - 1) : ((i % n) + n) % n; }

// Point by point, in plain double: each row's lattice points between its columns, each one's
// preimage, the kernel, the texel wrapped or clamped by the test's own arithmetic; lattice row r
// into accumulator r % 8, in order. The sums are those bit for bit.
TEST(TextureRows, EachAccumulatorIsItsRowsPointsWeightedByTheKernelInOrder) {
  int points = 0;
  for (const Case& c : cases(7)) {
    const TextureRowsIn& in = c.in;
    TextureSums expected;
    for (int r = 0; r < in.rows; ++r) {
      const int j = in.j0 + r * in.stride;
      const int f = std::max(in.i0, in.first[r]), l = std::min(in.i1, in.last[r]);
      int start = in.i0;
      while (start < f) start += in.stride;
      const float* row = in.texels + static_cast<std::ptrdiff_t>(wrapped(j, in.height, in.clamp_t)) * in.width;
      for (int i = start; i <= l; i += in.stride, ++points) {
        const double ds = i + 0.5 - in.cs, dt = j + 0.5 - in.ct;
        const double x = in.i00 * ds + in.i01 * dt, y = in.i10 * ds + in.i11 * dt;
        const double d = std::max(std::abs(x), std::abs(y));
        const double w = in.pyramid ? std::max(0.0, 1 - d) : (d <= in.radius ? 1.0 : 0.0);
        const double texel = row[wrapped(i, in.width, in.clamp_s)];
        const int a = r % kTextureRowsGroup;
        expected.sum[a] += w * texel, expected.weights[a] += w, expected.weighted += w > 0;
      }
    }
    TextureSums lanes;
    add_texture_rows(in, lanes);
    ASSERT_TRUE(same_bits(lanes, expected)) << lanes.total() << " against " << expected.total();
  }
  EXPECT_GT(points, 20000);
}

}  // namespace
}  // namespace fb76
