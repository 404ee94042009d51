// The 16-bit word formats, over all 65,536 codes, against a double-precision model.
#include "framebuffer/word.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace fb76 {
namespace {

template <class Word>
class WordFormat : public ::testing::Test {};
using Formats = ::testing::Types<DepthWord, IntensityWord>;
TYPED_TEST_SUITE(WordFormat, Formats);

constexpr double kLsb = 1.0 / 65535.0;

TYPED_TEST(WordFormat, EveryCodeRoundTripsExactly) {
  for (unsigned code = 0; code <= 0xFFFF; ++code) {
    const auto w = TypeParam::from_bits(static_cast<std::uint16_t>(code));
    ASSERT_EQ(w.bits(), code);
    ASSERT_EQ(TypeParam::from_real(w.to_real()).bits(), code) << "code " << code;
  }
}

TYPED_TEST(WordFormat, ConversionFromRealsIsWithinHalfAnLsb) {
  // Probe each code's neighbourhood: the code itself, both sides of each half-way point, and
  // points in between, measured against the unrounded value x * 65535.
  double worst = 0;
  for (unsigned code = 0; code < 0xFFFF; ++code) {
    for (double frac : {0.0, 0.1, 0.25, 0.4999, 0.5001, 0.75, 0.9}) {
      const double x = (code + frac) * kLsb;
      const double error = std::abs(TypeParam::from_real(x).to_real() - x);
      worst = std::max(worst, error);
      ASSERT_LE(error, 0.5 * kLsb * (1 + 1e-9)) << "x = " << x;
    }
  }
  EXPECT_GT(worst, 0.49 * kLsb);  // the probe really reached the half-way points
}

TYPED_TEST(WordFormat, ConversionIsMonotonic) {
  std::uint16_t previous = 0;
  for (int k = -1000; k <= 65535 * 4 + 1000; ++k) {
    const std::uint16_t code = TypeParam::from_real(k * 0.25 * kLsb).bits();
    ASSERT_GE(code, previous) << "at " << k;
    previous = code;
  }
}

TYPED_TEST(WordFormat, SaturatesAndIsExactAtTheEnds) {
  EXPECT_EQ(TypeParam::from_real(0.0).bits(), 0);
  EXPECT_EQ(TypeParam::from_real(1.0).bits(), 0xFFFF);
  EXPECT_EQ(TypeParam::from_real(-0.0).bits(), 0);
  EXPECT_EQ(TypeParam::from_real(-1e-300).bits(), 0);
  EXPECT_EQ(TypeParam::from_real(-5.0).bits(), 0);
  EXPECT_EQ(TypeParam::from_real(1.0 + 1e-12).bits(), 0xFFFF);
  EXPECT_EQ(TypeParam::from_real(1e300).bits(), 0xFFFF);
  EXPECT_EQ(TypeParam::from_real(std::numeric_limits<double>::infinity()).bits(), 0xFFFF);
  EXPECT_EQ(TypeParam::from_real(-std::numeric_limits<double>::infinity()).bits(), 0);
  // Ties round away from zero: exactly half way between codes 0 and 1 gives 1.
  EXPECT_EQ(TypeParam::from_real(0.5 * kLsb).bits(), 1);
}

TEST(WordFormat, NaNIsHarmlessInEachFormat) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(DepthWord::from_real(nan).bits(), 0xFFFF);  // the far plane: never wins a depth test
  EXPECT_EQ(IntensityWord::from_real(nan).bits(), 0);    // black
}

TEST(WordFormat, DisplayByteIsRoundedFromEveryCode) {
  for (unsigned code = 0; code <= 0xFFFF; ++code) {
    const double exact = code * 255.0 / 65535.0;
    const int byte = display_byte(IntensityWord::from_bits(static_cast<std::uint16_t>(code)));
    ASSERT_LE(std::abs(byte - exact), 0.5) << "code " << code;
  }
  EXPECT_EQ(display_byte(IntensityWord::from_bits(0)), 0);
  EXPECT_EQ(display_byte(IntensityWord::from_bits(0xFFFF)), 255);
  EXPECT_EQ(display_byte(IntensityWord::from_bits(257 * 100)), 100);  // 257 codes per byte step
}

TEST(WordFormat, PrintsItsNameValueAndOctalBits) {
  std::ostringstream os;
  os << DepthWord::from_bits(0100000) << " / " << IntensityWord::from_bits(0);
  EXPECT_EQ(os.str(), "depth 0.500008 (0100000) / intensity 0 (00)");
}

TEST(WordFormat, IsUsableAtCompileTime) {
  static_assert(DepthWord::from_real(1.0).bits() == 0xFFFF);
  static_assert(IntensityWord::from_bits(7).bits() == 7);
  static_assert(DepthWord::from_bits(1) < DepthWord::from_bits(2));
}

}  // namespace
}  // namespace fb76
