// DEC F_floating as the FP11 computes it (renderer/fp11_float.hpp), checked against exact
// computation: long double holds every product of two F fractions, every sum whose exponents
// differ by up to 38, and every double, exactly; quotients and square roots are checked by the
// inequalities that define their rounding, whose products long double also holds exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "renderer/fp11_float.hpp"

namespace fb76 {
namespace {

constexpr long double kMax = 0x1.fffffep+126L;  // (1 - 2^-24) 2^127
constexpr long double kMin = 0x1p-128L;

// What the FP11 must give for an exact value: 24 bits, half an LSB added to the magnitude and
// chopped (round) or chopped (chop); out of range it is zero and flagged.
struct Expected {
  long double value = 0;
  bool overflow = false, underflow = false;
};

Expected rounded(long double exact, Fp11Rounding r) {
  if (exact == 0) return {};
  const long double magnitude = std::fabs(exact);
  int e = 0;
  std::frexp(magnitude, &e);  // magnitude = f 2^e, f in [1/2, 1): the F exponent
  const long double lsb = std::ldexp(1.0L, e - 24);
  const long double t = magnitude / lsb;  // exact: a power of two
  const long double kept = r == Fp11Rounding::chop ? std::floor(t) : std::floor(t + 0.5L);
  const long double v = kept * lsb;
  if (v > kMax) return {0, true, false};
  if (v < kMin) return {0, false, true};
  return {std::copysign(v, exact)};
}

// The checks shared by the two roundings: each TEST_F body runs once for FT = 0 and once for FT = 1.
template <Fp11Rounding R>
struct Fp11Checks : ::testing::Test {
  using F = Fp11Float<R>;
  void SetUp() override { fp11_errors() = {}; }

  // A random F: random sign and fraction, an exponent field in [lo, hi].
  F random_f(int lo, int hi) {
    std::uniform_int_distribution<std::uint32_t> fraction(0, fp11::kFractionMask);
    std::uniform_int_distribution<int> exponent(lo, hi);
    const std::uint32_t sign = rng() & 1 ? fp11::kSignBit : 0u;
    const auto e = static_cast<std::uint32_t>(exponent(rng));  // in this order on every compiler
    return F::from_bits(sign | e << 23 | fraction(rng));
  }

  // The result and the error counts it left, against the expectation; the counts are reset.
  void expect_result(F got, const Expected& want, const char* what, long double a, long double b) {
    const Fp11Errors e = fp11_errors();
    fp11_errors() = {};
    EXPECT_EQ(static_cast<long double>(double(got)), want.value) << what << " " << double(a) << ", " << double(b);
    EXPECT_EQ(e.overflows, want.overflow ? 1u : 0u) << what << " " << double(a) << ", " << double(b);
    EXPECT_EQ(e.underflows, want.underflow ? 1u : 0u) << what << " " << double(a) << ", " << double(b);
  }

  // Whether q is the rounding of a positive exact value v = x / y (or sqrt x, with y = q): the
  // interval of values that round to q, [q, q + lsb) chopped or [q - lsb/2, q + lsb/2) rounded,
  // holds v, checked as lo y <= x < hi y with products long double holds exactly.
  static bool rounds_to(long double q, long double x, long double y) {
    int e = 0;
    std::frexp(q, &e);
    const long double lsb = std::ldexp(1.0L, e - 24);
    const long double lo = R == Fp11Rounding::chop ? q : q - lsb / 2;
    const long double hi = R == Fp11Rounding::chop ? q + lsb : q + lsb / 2;
    return lo * y <= x && x < hi * y;
  }

  std::mt19937 rng{1976};
};

#define FP11_BOTH(name)                                           \
  template <Fp11Rounding R>                                       \
  void name##_checks(Fp11Checks<R>& t);                           \
  using Fp11Round##name = Fp11Checks<Fp11Rounding::round>;        \
  using Fp11Chop##name = Fp11Checks<Fp11Rounding::chop>;          \
  TEST_F(Fp11Round##name, Rounds) { name##_checks(*this); }       \
  TEST_F(Fp11Chop##name, Chops) { name##_checks(*this); }         \
  template <Fp11Rounding R>                                       \
  void name##_checks(Fp11Checks<R>& t)

TEST(Fp11Format, WordsAsTheFp11StoresThem) {
  // 1.0 is 0.1 (binary) x 2^1: exponent 201 (octal), the leading 1 hidden: 040200 000000.
  EXPECT_EQ(Fp11Round(1.0).high_word(), 040200);
  EXPECT_EQ(Fp11Round(1.0).low_word(), 0);
  EXPECT_EQ(Fp11Round(-1.0).high_word(), 0140200);
  EXPECT_EQ(Fp11Round(0.5).high_word(), 040000);
  EXPECT_EQ(Fp11Round(3.0).high_word(), 040500);  // 0.11 x 2^2
  EXPECT_EQ(Fp11Round(0.0).bits(), 0u);
  // A "dirty zero" (exponent 0, fraction bits set) reads as zero.
  EXPECT_EQ(double(Fp11Round::from_bits(0x00001234u)), 0.0);
  EXPECT_EQ(double(std::numeric_limits<Fp11Round>::max()), static_cast<double>(kMax));
  EXPECT_EQ(double(std::numeric_limits<Fp11Round>::min()), static_cast<double>(kMin));
  EXPECT_EQ(double(std::numeric_limits<Fp11Round>::epsilon()), 0x1p-23);
  EXPECT_EQ(double(std::numeric_limits<Fp11Round>::lowest()), -static_cast<double>(kMax));
}

TEST(Fp11Format, EveryFractionOfAnExponentSurvivesTheTripThroughDouble) {
  fp11_errors() = {};
  // All 2^23 fractions of exponent 201 (octal), and every 97th of every other exponent.
  for (std::uint32_t e = 1; e <= 255; ++e) {
    const std::uint32_t step = e == 0201 ? 1 : 97;
    for (std::uint32_t f = 0; f <= fp11::kFractionMask; f += step) {
      for (std::uint32_t sign : {0u, fp11::kSignBit}) {
        const std::uint32_t bits = sign | e << 23 | f;
        const Fp11Round x = Fp11Round::from_bits(bits);
        const Fp11Chop y = Fp11Chop::from_bits(bits);
        if (Fp11Round(double(x)).bits() != bits || Fp11Chop(double(y)).bits() != bits) {
          ADD_FAILURE() << "bits " << std::hex << bits;
          return;
        }
      }
    }
  }
  EXPECT_EQ(fp11_errors().errors(), 0u);
}

FP11_BOTH(DoubleConversion) {
  auto& a = t;
  std::uniform_int_distribution<std::uint64_t> any_bits;
  for (int k = 0; k < 200000; ++k) {
    // Doubles of every magnitude F can hold and some beyond either end.
    std::uint64_t bits = any_bits(a.rng);
    const int exponent = 1023 - 140 + static_cast<int>(bits % 280);
    bits = (bits & 0x800fffffffffffffull) | static_cast<std::uint64_t>(exponent) << 52;
    const double d = std::bit_cast<double>(bits);
    a.expect_result(Fp11Float<R>(d), rounded(d, R), "convert", d, 0);
  }
}

FP11_BOTH(ConversionTiesGoAwayFromZeroOrAreChopped) {
  auto& a = t;
  std::uniform_int_distribution<std::uint32_t> fraction(0, fp11::kFractionMask);
  for (int k = 0; k < 100000; ++k) {
    const long double kept = 0x1p23L + fraction(a.rng);  // a 24-bit fraction
    const int scale = static_cast<int>(a.rng() % 200) - 100;
    for (long double sign : {1.0L, -1.0L}) {
      const long double tie = sign * std::ldexp(kept + 0.5L, scale);  // halfway between two F numbers
      const long double want = sign * std::ldexp(R == Fp11Rounding::round ? kept + 1 : kept, scale);
      const Fp11Float<R> got(static_cast<double>(tie));
      if (double(got) != static_cast<double>(want)) {
        ADD_FAILURE() << "tie " << static_cast<double>(tie) << " gave " << double(got);
        return;
      }
    }
  }
}

FP11_BOTH(Extremes) {
  using F = Fp11Float<R>;
  auto& a = t;
  a.expect_result(F(static_cast<double>(kMax)), {kMax}, "largest", kMax, 0);
  a.expect_result(F(static_cast<double>(kMin)), {kMin}, "smallest", kMin, 0);
  // Half an LSB over the largest: rounding carries out of the exponent, chopping does not.
  const long double over = kMax + 0x1p102L;
  a.expect_result(F(static_cast<double>(over)), R == Fp11Rounding::round ? Expected{0, true} : Expected{kMax},
                  "over the largest", over, 0);
  // Just under the smallest: rounding reaches it (underflow is judged after rounding).
  const long double under = kMin * (1 - 0x1p-25L);
  a.expect_result(F(static_cast<double>(under)), R == Fp11Rounding::round ? Expected{kMin} : Expected{0, false, true},
                  "under the smallest", under, 0);
  a.expect_result(F(0x1p-129), {0, false, true}, "2^-129", 0x1p-129L, 0);
  a.expect_result(F(1e300), {0, true}, "1e300", 1e300L, 0);
  // No infinity: the largest times two is an overflow, stored as zero.
  const F largest = std::numeric_limits<F>::max();
  a.expect_result(largest * F(2), {0, true}, "max * 2", kMax, 2);
  a.expect_result(largest + largest, {0, true}, "max + max", kMax, kMax);
  a.expect_result(std::numeric_limits<F>::min() / F(2), {0, false, true}, "min / 2", kMin, 2);
  EXPECT_EQ(double(F(1) / F(0)), 0.0);
  EXPECT_EQ(fp11_errors().divisions_by_zero, 1u);
  EXPECT_EQ(double(F(std::numeric_limits<double>::infinity())), 0.0);
  EXPECT_EQ(double(sqrt(F(-1))), 0.0);
  EXPECT_EQ(fp11_errors().bad_operands, 2u);
}

FP11_BOTH(AdditionAndSubtraction) {
  using F = Fp11Float<R>;
  auto& a = t;
  for (int k = 0; k < 300000; ++k) {
    const F x = a.random_f(1, 255);
    // Exponents up to 38 apart (so that long double holds the exact sum), some beyond the range.
    const int ex = fp11::exponent_field(x.bits());
    const int apart = static_cast<int>(a.rng() % 39);  // drawn before the sign, on every compiler
    const int ey = std::clamp(ex - apart * (a.rng() & 1 ? 1 : -1), 1, 255);
    const F y = a.random_f(ey, ey);
    const long double lx = double(x), ly = double(y);
    a.expect_result(x + y, rounded(lx + ly, R), "add", lx, ly);
    a.expect_result(x - y, rounded(lx - ly, R), "subtract", lx, ly);
  }
  // Far apart: rounding keeps the larger; chopping a difference takes its magnitude one LSB down.
  const F one(1), tiny(0x1p-60);
  EXPECT_EQ(double(one + tiny), 1.0);
  EXPECT_EQ(double(one - tiny), R == Fp11Rounding::round ? 1.0 : 1.0 - 0x1p-24);
  EXPECT_EQ(double(-one + tiny), R == Fp11Rounding::round ? -1.0 : -(1.0 - 0x1p-24));
  EXPECT_EQ(double(F(3) + F(-3)), 0.0);
}

FP11_BOTH(Multiplication) {
  auto& a = t;
  for (int k = 0; k < 300000; ++k) {
    const auto x = a.random_f(1, 255), y = a.random_f(1, 255);  // over- and underflows included
    const long double lx = double(x), ly = double(y);
    a.expect_result(x * y, rounded(lx * ly, R), "multiply", lx, ly);
  }
  // A tie: 1.5 (1 + 2^-23) = 1.5 + 2^-23 + 2^-24, one LSB of 1.5 and a half.
  using F = Fp11Float<R>;
  EXPECT_EQ(double(F(1.5) * F(1 + 0x1p-23)), R == Fp11Rounding::round ? 1.5 + 0x1p-22 : 1.5 + 0x1p-23);
  EXPECT_EQ(double(F(-1.5) * F(1 + 0x1p-23)), R == Fp11Rounding::round ? -(1.5 + 0x1p-22) : -(1.5 + 0x1p-23));
}

FP11_BOTH(Division) {
  auto& a = t;
  for (int k = 0; k < 300000; ++k) {
    // Exponents that keep the quotient in range: its bounds are checked separately (Extremes).
    const auto x = a.random_f(96, 160), y = a.random_f(96, 160);
    const auto q = x / y;
    const long double lx = std::fabs(static_cast<long double>(double(x))), ly = std::fabs(static_cast<long double>(double(y)));
    const long double lq = double(q);
    const bool sign_ok = (lq < 0) == ((double(x) < 0) != (double(y) < 0));
    if (!sign_ok || !Fp11Checks<R>::rounds_to(std::fabs(lq), lx, ly)) {
      ADD_FAILURE() << double(x) << " / " << double(y) << " gave " << double(q);
      return;
    }
  }
  EXPECT_EQ(fp11_errors().errors(), 0u);
  using F = Fp11Float<R>;
  EXPECT_EQ(double(F(1) / F(3)), R == Fp11Rounding::round ? 0x1.555556p-2 : 0x1.555554p-2);
}

FP11_BOTH(SquareRoot) {
  auto& a = t;
  for (int k = 0; k < 300000; ++k) {
    const auto x = abs(a.random_f(1, 255));
    const long double lx = double(x), r = double(sqrt(x));
    // r is the rounding of sqrt(x) when lo^2 <= x < hi^2, lo and hi as in rounds_to.
    int e = 0;
    std::frexp(r, &e);
    const long double lsb = std::ldexp(1.0L, e - 24);
    const long double lo = R == Fp11Rounding::chop ? r : r - lsb / 2, hi = R == Fp11Rounding::chop ? r + lsb : r + lsb / 2;
    if (!(lo * lo <= lx && lx < hi * hi)) {
      ADD_FAILURE() << "sqrt " << double(lx) << " gave " << double(r);
      return;
    }
  }
  using F = Fp11Float<R>;
  EXPECT_EQ(double(sqrt(F(4))), 2.0);
  EXPECT_EQ(double(sqrt(F(0))), 0.0);
}

TEST(Fp11Format, ComparesFloorsAndCeilingsAreExact) {
  EXPECT_LT(Fp11Round(1.0), Fp11Round(1.0 + 0x1p-23));
  EXPECT_LT(Fp11Round(-2.0), Fp11Round(-1.0));
  EXPECT_EQ(double(floor(Fp11Round(-2.5))), -3.0);
  EXPECT_EQ(double(ceil(Fp11Round(2.25))), 3.0);
  EXPECT_EQ(double(floor(Fp11Round(0x1.fffffep22))), 0x1.fffffcp22);  // 8388607.5 -> 8388607
  EXPECT_EQ(static_cast<int>(Fp11Round(-2.75)), -2);  // chops, as STCFI
  EXPECT_EQ(double(abs(Fp11Round(-2.75))), 2.75);
  EXPECT_EQ((-Fp11Round(0.0)).bits(), 0u);  // no minus zero
}

}  // namespace
}  // namespace fb76
