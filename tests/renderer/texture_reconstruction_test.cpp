// The small footprints' integral on the bilinear reconstruction in lanes
// (renderer/texture_reconstruction.hpp): both widths give the same sums bit for bit, and each
// accumulator holds exactly what Texture::bilinear's samples at its points, weighted by the
// kernel and added in the stated order, come to, read in place or wrapped and clamped at the
// texture's edges.
#include "renderer/texture_reconstruction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "renderer/lane_builds.hpp"
#include "renderer/texture.hpp"

namespace fb76 {
namespace {

constexpr int kSize = 64;

Texture random_texture(WrapMode s = WrapMode::repeat, WrapMode t = WrapMode::repeat) {
  std::vector<float> texels(kSize * kSize);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0, 1);
  for (float& v : texels) v = unit(rng);
  return Texture(kSize, kSize, texels, s, t);
}

ReconstructionIn footprint(const Texture& t, bool inside, double cs, double ct, double j00, double j01, double j10,
                           double j11, bool pyramid) {
  return {.texels = t.texels().data(), .width = t.width(), .height = t.height(),
          .clamp_s = t.wrap_s() == WrapMode::clamp, .clamp_t = t.wrap_t() == WrapMode::clamp, .inside = inside,
          .cs = cs, .ct = ct, .j00 = j00, .j01 = j01, .j10 = j10, .j11 = j11,
          .radius = pyramid ? 1.0 : 0.5, .pyramid = pyramid};
}

// Random small footprints well inside the texture: any orientation, up to a few texels a pixel,
// both kernels.
std::vector<ReconstructionIn> cases(const Texture& t, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(8, kSize - 8), coefficient(-2.5, 2.5), unit(0, 1);
  std::vector<ReconstructionIn> out;
  for (int k = 0; k < 500; ++k) {
    const double cs = centre(rng), ct = centre(rng), j00 = coefficient(rng), j01 = coefficient(rng);
    const double j10 = coefficient(rng), j11 = coefficient(rng);
    out.push_back(footprint(t, true, cs, ct, j00, j01, j10, j11, unit(rng) < 0.5));
  }
  return out;
}

// Footprints over and beyond the texture's edges, read wrapped or clamped: near them, a few
// periods out and, in a few, beyond any int (where the floors are the library's).
std::vector<ReconstructionIn> edge_cases(const Texture& t, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> near(-6, kSize + 6), far(-5.0 * kSize, 5.0 * kSize), huge(-4e9, 4e9);
  std::uniform_real_distribution<double> coefficient(-2.5, 2.5), unit(0, 1);
  std::vector<ReconstructionIn> out;
  for (int k = 0; k < 500; ++k) {
    auto& where = k % 10 == 0 ? huge : k % 3 == 0 ? far : near;
    const double cs = where(rng), ct = where(rng), j00 = coefficient(rng), j01 = coefficient(rng);
    const double j10 = coefficient(rng), j11 = coefficient(rng);
    out.push_back(footprint(t, false, cs, ct, j00, j01, j10, j11, unit(rng) < 0.5));
  }
  return out;
}

bool same_bits(const ReconstructionSums& a, const ReconstructionSums& b) {
  return std::memcmp(a.sum, b.sum, sizeof a.sum) == 0 && std::memcmp(a.weights, b.weights, sizeof a.weights) == 0 &&
         a.weighted == b.weighted;
}

TEST(TextureReconstruction, BothWidthsGiveTheSameSumsBitForBit) {
  if (!avx2_lanes_available()) GTEST_SKIP() << "the processor has no AVX2: one width only";
  const Texture t = random_texture();
  for (const ReconstructionIn& in : cases(t, 3)) {
    ReconstructionSums two, four;
    integrate_reconstruction_2(in, two);
    integrate_reconstruction_4(in, four);
    ASSERT_TRUE(same_bits(two, four));
  }
}

// Point (a, b) into accumulator 2 (b % 2) + a % 2, rows in turn, each row's points in turn,
// by Texture::bilinear and the kernel's definition, in plain double.
ReconstructionSums by_definition(const Texture& t, const ReconstructionIn& in, std::uint64_t& zero_weights) {
  ReconstructionSums expected;
  for (int b = 0; b < kReconstructionPoints; ++b)
    for (int a = 0; a < kReconstructionPoints; ++a) {
      const double dx = reconstruction_offset(in.radius, a), dy = reconstruction_offset(in.radius, b);
      const double s = in.cs + in.j00 * dx + in.j01 * dy, tt = in.ct + in.j10 * dx + in.j11 * dy;
      const double m = std::max(std::abs(dx), std::abs(dy));
      const double w = in.pyramid ? std::max(0.0, 1 - m) : (m <= in.radius ? 1.0 : 0.0);
      const int p = 2 * (b % 2) + a % 2;
      expected.sum[p] += w * t.bilinear(s, tt), expected.weights[p] += w, expected.weighted += w > 0;
      zero_weights += !(w > 0);
    }
  return expected;
}

TEST(TextureReconstruction, EachAccumulatorIsItsPointsSamplesWeightedInOrder) {
  const Texture t = random_texture();
  std::uint64_t zero_weights = 0;
  for (const ReconstructionIn& in : cases(t, 7)) {
    const ReconstructionSums expected = by_definition(t, in, zero_weights);
    ReconstructionSums lanes;
    integrate_reconstruction(in, lanes);
    ASSERT_TRUE(same_bits(lanes, expected)) << lanes.total() << " against " << expected.total();
  }
  EXPECT_EQ(zero_weights, 0u);  // every point lies inside the kernel's support
}

TEST(TextureReconstruction, AtTheEdgesEachPointIsTheTexturesOwnWrappedOrClampedSample) {
  for (WrapMode s : {WrapMode::repeat, WrapMode::clamp})
    for (WrapMode w : {WrapMode::repeat, WrapMode::clamp}) {
      const Texture t = random_texture(s, w);
      std::uint64_t zero_weights = 0;
      for (const ReconstructionIn& in : edge_cases(t, 17)) {
        const ReconstructionSums expected = by_definition(t, in, zero_weights);
        ReconstructionSums two, lanes;
        integrate_reconstruction_2(in, two);
        ASSERT_TRUE(same_bits(two, expected)) << in.cs << ", " << in.ct;
        integrate_reconstruction(in, lanes);
        ASSERT_TRUE(same_bits(lanes, expected)) << in.cs << ", " << in.ct;
      }
    }
}

// The kernel's weights are kept for the thread's last kernel (renderer/texture_reconstruction.cpp):
// each footprint still has its own kernel's, at either width, in a sequence of kernels where the
// next has another shape and the same radius, another radius and the same shape, or is the same.
TEST(TextureReconstruction, EachFootprintHasItsOwnKernelsWeights) {
  const Texture t = random_texture();
  struct Kernel {
    double radius;
    bool pyramid;
  };
  const Kernel sequence[] = {{1, true}, {1, false}, {1, false}, {0.5, false}, {0.5, true}, {0.5, true},
                             {1.5, true}, {0.75, true}, {0.75, false}, {1, true}};
  std::uint64_t zero_weights = 0;
  int k = 0;
  for (ReconstructionIn in : cases(t, 13)) {
    const Kernel& kernel = sequence[k++ % std::size(sequence)];
    in.radius = kernel.radius, in.pyramid = kernel.pyramid;
    const ReconstructionSums expected = by_definition(t, in, zero_weights);
    const auto where = [&] { return "radius " + std::to_string(in.radius) + (in.pyramid ? ", pyramid" : ", box"); };
    ReconstructionSums two, four;
    integrate_reconstruction_2(in, two);
    ASSERT_TRUE(same_bits(two, expected)) << where();
    if (!avx2_lanes_available()) continue;
    integrate_reconstruction_4(in, four);
    ASSERT_TRUE(same_bits(four, expected)) << where();
  }
  EXPECT_GT(zero_weights, 0u);  // the pyramid of radius 1.5 has points outside its support
}

}  // namespace
}  // namespace fb76
