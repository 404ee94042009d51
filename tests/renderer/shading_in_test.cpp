// The shading in each arithmetic (renderer/shading_in.hpp): double precision is the plain model
// itself, bit for bit; the other modes compute the normal and the lighting model in their own
// numbers, so their results are numbers of the mode, as close to double's as its precision allows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "renderer/fp11_float.hpp"
#include "renderer/shading_in.hpp"

namespace fb76 {
namespace {

// A curved patch (a saddle) and a lit, glossy object: every term of the model is at work.
BezierPatch saddle() {
  BezierPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.p[4 * i + j] = Vec3(i, j, 0.3 * (i - 1.5) * (j - 1.5) + 0.1 * i * i);
  return p;
}

SceneObject glossy() {
  SceneObject o;
  o.shade = 0.7, o.glossiness = 0.4, o.exponent = 12, o.reflectivity = 0.2;
  return o;
}

bool is_fp11_number(double x) { return double(Fp11Round(x)) == x && double(Fp11Chop(x)) == x; }

TEST(ShadingIn, DoubleIsThePlainModel) {
  const BezierPatch p = saddle();
  const Light light{glm::normalize(Vec3(0.3, -0.4, 1)), 0.05};
  std::mt19937 rng(1976);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 1000; ++k) {
    const double u = unit(rng), v = unit(rng);
    const BezierPatch::Frame f = p.frame(u, v);
    const SurfaceSample s{f.normal, glm::normalize(Vec3(0.1, 0.2, 1)), unit(rng), unit(rng)};
    ASSERT_EQ(normal_in(Arithmetic::double_precision, p, u, v, f.normal), f.normal);
    ASSERT_EQ(intensity_in(Arithmetic::double_precision, light, glossy(), s), intensity(light, glossy(), s));
  }
}

TEST(ShadingIn, TheOtherModesComputeInTheirOwnNumbers) {
  const BezierPatch p = saddle();
  const Light light{glm::normalize(Vec3(0.3, -0.4, 1)), 0.05};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.01, 0.99);
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const double u = unit(rng), v = unit(rng);
    const Vec3 plain = p.frame(u, v).normal;
    const SurfaceSample s{plain, glm::normalize(Vec3(0.1, 0.2, 1)), unit(rng), unit(rng)};
    const double exact = intensity(light, glossy(), s);
    for (Arithmetic a : {Arithmetic::host_float, Arithmetic::fp11, Arithmetic::fp11_chop, Arithmetic::fixed,
                         Arithmetic::fixed_trunc}) {
      const Vec3 n = normal_in(a, p, u, v, plain);
      const double i = intensity_in(a, light, glossy(), s);
      // 24-bit numbers: a few units in the last place of each.
      ASSERT_NEAR(glm::length(n - plain), 0, 1e-6) << arithmetic_name(a);
      ASSERT_NEAR(i, exact, 1e-6) << arithmetic_name(a);
      if (a != Arithmetic::host_float) {
        ASSERT_TRUE(is_fp11_number(i) && is_fp11_number(n.x) && is_fp11_number(n.y) && is_fp11_number(n.z))
            << arithmetic_name(a) << " " << i;
      } else {
        ASSERT_EQ(static_cast<double>(static_cast<float>(i)), i);
      }
      differ += i != exact;
    }
  }
  EXPECT_GT(differ, 4000);  // nearly always: the model was computed in the mode, not in double
  EXPECT_EQ(fp11_errors().errors(), 0u);
}

// Where the patch collapses to a point (a derivative zero in double, rounding noise in 24 bits)
// every mode takes double's limit normal.
TEST(ShadingIn, ADegeneratePointKeepsTheLimitNormal) {
  BezierPatch p = saddle();
  for (int j = 0; j < 4; ++j) p.p[j] = Vec3(0, 1.5, 0.2);  // the row u = 0 collapsed
  const Vec3 limit = p.frame(0, 0.37).normal;
  ASSERT_GT(glm::length(limit), 0.99);
  for (Arithmetic a : {Arithmetic::host_float, Arithmetic::fp11, Arithmetic::fp11_chop, Arithmetic::fixed})
    EXPECT_EQ(normal_in(a, p, 0, 0.37, limit), limit) << arithmetic_name(a);
}

}  // namespace
}  // namespace fb76
