// Q16.16 fixed point (renderer/fixed_point.hpp), checked against exact computation: 64-bit
// integers hold every sum and product of two numbers exactly, long double every double and every
// such product divided by a power of two; the halving's rounding is checked in both kinds, and
// every result out of range must be saturated and counted, never wrapped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "renderer/fixed_point.hpp"

namespace fb76 {
namespace {

constexpr std::int64_t kMaxRaw = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t kMinRaw = std::numeric_limits<std::int32_t>::min();

// What a result must be: the exact value (in units of 2^-16) saturated, and whether it overflowed.
struct Expected {
  std::int64_t raw;
  bool overflow;
};
Expected saturated(long double exact_raw) {
  if (exact_raw > kMaxRaw) return {kMaxRaw, true};
  if (exact_raw < kMinRaw) return {kMinRaw, true};
  return {static_cast<std::int64_t>(exact_raw), false};
}

// x / 2^n as the halving kind rounds it: truncation to minus infinity, or a half up.
long double divided(long double x, int n, FixedHalving h) {
  const long double q = std::ldexp(x, -n);  // exact
  return h == FixedHalving::truncate ? std::floor(q) : std::floor(q + 0.5L);
}

template <FixedHalving H>
struct FixedChecks : ::testing::Test {
  using F = Fixed<H>;
  void SetUp() override { fp11_errors() = {}; }

  void expect(F got, const Expected& want, const char* what, std::int64_t a, std::int64_t b = 0) {
    const std::uint64_t overflows = fp11_errors().fixed_overflows;
    fp11_errors() = {};
    EXPECT_EQ(got.raw(), want.raw) << what << " " << a << ", " << b;
    EXPECT_EQ(overflows, want.overflow ? 1u : 0u) << what << " " << a << ", " << b;
  }

  // A random number: mostly of random size (so that sums and products reach the ends), some at
  // the ends themselves.
  std::int32_t random_raw() {
    switch (rng() % 8) {
      case 0: return static_cast<std::int32_t>(kMaxRaw - static_cast<std::int64_t>(rng() % 4));
      case 1: return static_cast<std::int32_t>(kMinRaw + static_cast<std::int64_t>(rng() % 4));
      default: {
        const int bits = static_cast<int>(rng() % 32);
        const auto magnitude = static_cast<std::int64_t>(rng() & ((std::uint64_t{1} << bits) - 1));
        return static_cast<std::int32_t>(rng() & 1 ? -magnitude : magnitude);
      }
    }
  }

  std::mt19937_64 rng{1976};
};

#define FIXED_TEST(name)                                             \
  template <FixedHalving H>                                          \
  void name##_checks(FixedChecks<H>& t);                             \
  using FixedRound##name = FixedChecks<FixedHalving::round>;         \
  using FixedTrunc##name = FixedChecks<FixedHalving::truncate>;      \
  TEST_F(FixedRound##name, Rounds) { name##_checks(*this); }         \
  TEST_F(FixedTrunc##name, Truncates) { name##_checks(*this); }      \
  template <FixedHalving H>                                          \
  void name##_checks(FixedChecks<H>& t)

// From double: the nearest multiple of 2^-16, a half away from zero (the net's load, the same in
// both kinds); beyond either end, and for infinities and NaN, an overflow.
FIXED_TEST(FromDouble) {
  using F = typename FixedChecks<H>::F;
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < 200000; ++k) {
    const double mantissa = unit(t.rng);  // drawn one by one: a call's arguments have no order
    const double d = std::ldexp(mantissa, static_cast<int>(t.rng() % 40) - 22);  // 2^-22 to 2^17
    const long double scaled = static_cast<long double>(d) * 65536;
    const long double nearest = std::copysign(std::floor(std::fabs(scaled) + 0.5L), scaled);
    t.expect(F(d), saturated(nearest), "from double", static_cast<std::int64_t>(scaled));
  }
  for (std::int64_t r = -70000; r <= 70000; r += 7) {  // exact ties, both signs
    const double tie = (static_cast<double>(r) + 0.5) / 65536;
    t.expect(F(tie), {r >= 0 ? r + 1 : r, false}, "tie", r);
  }
  t.expect(F(32767.99999), {kMaxRaw, false}, "just under the top", 0);
  t.expect(F(32768.0), {kMaxRaw, true}, "the top", 0);
  t.expect(F(-32768.0), {kMinRaw, false}, "the bottom", 0);
  t.expect(F(-32768.00001), {kMinRaw, true}, "under the bottom", 0);
  t.expect(F(1e300), {kMaxRaw, true}, "huge", 0);
  t.expect(F(-std::numeric_limits<double>::infinity()), {kMinRaw, true}, "-inf", 0);
  t.expect(F(std::numeric_limits<double>::quiet_NaN()), {0, true}, "NaN", 0);
}

// To double exactly, and into the FP11 with one rounding by its FT bit (the double is exact, and
// Fp11Float's own conversion from it is checked against exact rounding in fp11_float_test.cpp).
FIXED_TEST(IntoDoubleAndTheFp11) {
  using F = typename FixedChecks<H>::F;
  const auto check = [&](std::int32_t r) {
    const F f = F::from_raw(r);
    ASSERT_EQ(static_cast<long double>(f.to_double()), std::ldexp(static_cast<long double>(r), -16)) << r;
    ASSERT_EQ(F(f.to_double()).raw(), r) << r;
    ASSERT_EQ(Fp11Round(f).bits(), Fp11Round(f.to_double()).bits()) << r;
    ASSERT_EQ(Fp11Chop(f).bits(), Fp11Chop(f.to_double()).bits()) << r;
  };
  for (std::int32_t r = -(1 << 17); r <= (1 << 17); ++r) check(r);
  for (std::int32_t r : {static_cast<std::int32_t>(kMaxRaw), static_cast<std::int32_t>(kMinRaw), (1 << 24) + 1,
                         (1 << 25) + 2, (1 << 25) + 1, -((1 << 25) + 2)})
    check(r);
  for (int k = 0; k < 300000; ++k) check(t.random_raw());
  EXPECT_EQ(fp11_errors().errors(), 0u);
  // Over 24 significant bits the FP11 rounds: 2^25 + 2 units is a tie.
  EXPECT_EQ(double(Fp11Round(F::from_raw((1 << 25) + 2))), (std::ldexp(1.0, 25) + 4) / 65536);
  EXPECT_EQ(double(Fp11Chop(F::from_raw((1 << 25) + 2))), std::ldexp(1.0, 25) / 65536);
}

FIXED_TEST(SumsAndDifferences) {
  using F = typename FixedChecks<H>::F;
  for (int k = 0; k < 300000; ++k) {
    const std::int64_t a = t.random_raw(), b = t.random_raw();
    const F x = F::from_raw(static_cast<std::int32_t>(a)), y = F::from_raw(static_cast<std::int32_t>(b));
    t.expect(x + y, saturated(static_cast<long double>(a + b)), "sum", a, b);
    t.expect(x - y, saturated(static_cast<long double>(a - b)), "difference", a, b);
  }
  t.expect(-F::from_raw(static_cast<std::int32_t>(kMinRaw)), {kMaxRaw, true}, "-(-32768)", kMinRaw);
  t.expect(F(32767) + F(1), {kMaxRaw, true}, "32767 + 1", 0);
  t.expect(F(-32768) - F(1.0 / 65536), {kMinRaw, true}, "-32768 - 2^-16", 0);
}

// The 64-bit product, exact, shifted back by 16 with the kind's rounding.
FIXED_TEST(Products) {
  using F = typename FixedChecks<H>::F;
  for (int k = 0; k < 300000; ++k) {
    const std::int64_t a = t.random_raw(), b = t.random_raw();
    const F x = F::from_raw(static_cast<std::int32_t>(a)), y = F::from_raw(static_cast<std::int32_t>(b));
    t.expect(x * y, saturated(divided(static_cast<long double>(a * b), 16, H)), "product", a, b);
  }
  t.expect(F(1.5) * F(-2), {-3 * 65536, false}, "1.5 x -2", 0);
  t.expect(F(256) * F(128), {kMaxRaw, true}, "256 x 128", 0);
  // 2^-16 x 0.5: a half unit, kept by the rounding shift, dropped by the truncating one.
  t.expect(F::from_raw(1) * F(0.5), {H == FixedHalving::round ? 1 : 0, false}, "a half unit", 1);
  t.expect(F::from_raw(-1) * F(0.5), {H == FixedHalving::round ? 0 : -1, false}, "minus a half unit", -1);
}

// The halving of every number in a band about zero and at the ends: one arithmetic shift,
// rounding a half up (ASR, ADC) or to minus infinity (ASR); never an overflow.
FIXED_TEST(Halvings) {
  using F = typename FixedChecks<H>::F;
  const auto check = [&](std::int64_t r) {
    const F h = half(F::from_raw(static_cast<std::int32_t>(r)));
    ASSERT_EQ(h.raw(), static_cast<std::int64_t>(divided(static_cast<long double>(r), 1, H))) << r;
  };
  for (std::int64_t r = -(1 << 20); r <= (1 << 20); ++r) check(r);
  for (std::int64_t r = kMaxRaw - 1000; r <= kMaxRaw; ++r) check(r), check(-r - 1);
  EXPECT_EQ(fp11_errors().fixed_overflows, 0u);
  // The ties go one way in each kind, whatever the sign: a bias of a quarter unit a halving.
  EXPECT_EQ(half(F::from_raw(3)).raw(), H == FixedHalving::round ? 2 : 1);
  EXPECT_EQ(half(F::from_raw(-3)).raw(), H == FixedHalving::round ? -1 : -2);
  long double bias = 0;
  for (int k = 0; k < 100000; ++k) {
    const std::int64_t r = t.random_raw();
    bias += half(F::from_raw(static_cast<std::int32_t>(r))).raw() - static_cast<long double>(r) / 2;
  }
  EXPECT_NEAR(static_cast<double>(bias / 100000), H == FixedHalving::round ? 0.25 : -0.25, 0.01);
}

// De Casteljau's step: the 32-bit sum, then the halving; a sum out of range is an overflow even
// where the midpoint itself would fit (the 1976 sum had 32 bits).
FIXED_TEST(Midpoints) {
  using F = typename FixedChecks<H>::F;
  for (int k = 0; k < 300000; ++k) {
    const std::int64_t a = t.random_raw(), b = t.random_raw();
    const Expected sum = saturated(static_cast<long double>(a + b));
    const Expected want{static_cast<std::int64_t>(divided(static_cast<long double>(sum.raw), 1, H)), sum.overflow};
    t.expect(midpoint(F::from_raw(static_cast<std::int32_t>(a)), F::from_raw(static_cast<std::int32_t>(b))), want,
             "midpoint", a, b);
  }
  t.expect(midpoint(F(20000), F(20000)), {static_cast<std::int64_t>(divided(kMaxRaw, 1, H)), true}, "20000 and 20000", 0);
  t.expect(midpoint(F(-1), F(1)), {0, false}, "-1 and 1", 0);
}

// Comparisons are those of the integers.
TEST(FixedPoint, ComparesAsItsIntegers) {
  EXPECT_LT(FixedRound(-0.5), FixedRound(0.25));
  EXPECT_EQ(FixedRound(2.0), FixedRound::from_raw(2 << 16));
  EXPECT_GT(FixedTrunc::from_raw(1), FixedTrunc(0.0));
}

}  // namespace
}  // namespace fb76
