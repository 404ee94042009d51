// A Q16.16 fixed-point number, the subdivision's net in `--arith fixed` and `fixed-trunc`
// (docs/fp11-arithmetic.md, "Fixed point"): a signed 32-bit integer counting 2^-16, held as
// the PDP-11 would hold it, in two words, the integer part in the high word and the fraction in
// the low one. 32-bit sums were ADD, ADC; halvings ASR, ROR (and ADC to round); products MUL
// pairs; a 32-bit integer went to the FP11 with LDCLF.
//
// Range [-32768, 32768 - 2^-16]: a homogeneous screen coordinate X = x W of the 512-pixel picture
// fits up to W = 64 with room for off-screen control points. Resolution 2^-16 (1.5e-5): far finer
// than Newton's goal on screen (1.2e-4 pixel in F_floating), but a fifth of a depth code at the
// teapot's range. A result out of range is an overflow: counted (fp11_errors().fixed_overflows)
// and saturated to the nearest end, never wrapped.
//
// The halving's rounding is the type's parameter: truncation is an arithmetic shift (ASR), which
// rounds towards minus infinity; rounding adds the bit shifted out back (ASR, ADC), which rounds
// a half (every odd number halved is one) towards plus infinity. Products round in the same way.
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>

#include "renderer/fp11_float.hpp"

namespace fb76 {

enum class FixedHalving { round, truncate };

namespace fixed {

inline constexpr int kFractionBits = 16;
inline constexpr std::int64_t kOne = std::int64_t{1} << kFractionBits;
inline constexpr std::int64_t kMaxRaw = std::numeric_limits<std::int32_t>::max();
inline constexpr std::int64_t kMinRaw = std::numeric_limits<std::int32_t>::min();

void note_overflow();  // counts it in fp11_errors()

// A wide exact result into the 32-bit word: saturated (and counted) when it does not fit.
constexpr std::int32_t narrowed(std::int64_t v) {
  if (v > kMaxRaw || v < kMinRaw) {
    if (!std::is_constant_evaluated()) note_overflow();
    return static_cast<std::int32_t>(v > kMaxRaw ? kMaxRaw : kMinRaw);
  }
  return static_cast<std::int32_t>(v);
}

// v / 2^n of a two's-complement integer by arithmetic shifts (C++20: >> of a negative number is
// arithmetic): the shift alone, or with the last bit shifted out added back.
template <FixedHalving H>
constexpr std::int64_t shifted(std::int64_t v, int n) {
  const std::int64_t floor = v >> n;
  return H == FixedHalving::truncate ? floor : floor + ((v >> (n - 1)) & 1);
}

}  // namespace fixed

template <FixedHalving H>
class Fixed {
 public:
  Fixed() = default;  // trivial, as GLM's vectors need
  // The nearest number (a half away from zero); out of range (or not a number) an overflow.
  explicit Fixed(double d) : raw_(from_double(d)) {}

  static constexpr Fixed from_raw(std::int32_t r) {
    Fixed f;
    f.raw_ = r;
    return f;
  }
  constexpr std::int32_t raw() const { return raw_; }
  constexpr double to_double() const { return static_cast<double>(raw_) / fixed::kOne; }  // exact

  // Into the FP11 (LDCLF, then the binary point: an exact change of exponent): the 32 bits
  // rounded to F's 24 once, by the FP11's FT bit. Implicit: the core reads the net's
  // coordinates wherever it computes with them, and computes in F.
  template <Fp11Rounding R>
  constexpr operator Fp11Float<R>() const {  // NOLINT: implicit
    if (raw_ == 0) return Fp11Float<R>::from_bits(0);
    const bool negative = raw_ < 0;
    const auto magnitude = static_cast<std::uint64_t>(negative ? -std::int64_t{raw_} : std::int64_t{raw_});
    return Fp11Float<R>::from_bits(fp11::pack<R>(negative, magnitude, -fixed::kFractionBits).bits);
  }

  friend constexpr Fixed operator+(Fixed a, Fixed b) { return from_raw(fixed::narrowed(std::int64_t{a.raw_} + b.raw_)); }
  friend constexpr Fixed operator-(Fixed a, Fixed b) { return from_raw(fixed::narrowed(std::int64_t{a.raw_} - b.raw_)); }
  // The 64-bit product, exact, brought back to 16 fraction bits by the type's shift.
  friend constexpr Fixed operator*(Fixed a, Fixed b) {
    return from_raw(fixed::narrowed(fixed::shifted<H>(std::int64_t{a.raw_} * b.raw_, fixed::kFractionBits)));
  }
  constexpr Fixed operator-() const { return from_raw(fixed::narrowed(-std::int64_t{raw_})); }
  // The split's halving: one arithmetic shift.
  friend constexpr Fixed half(Fixed a) { return from_raw(static_cast<std::int32_t>(fixed::shifted<H>(a.raw_, 1))); }
  // De Casteljau's step: the 32-bit sum (an overflow if it does not fit), then the halving.
  friend constexpr Fixed midpoint(Fixed a, Fixed b) { return half(a + b); }

  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
  friend constexpr auto operator<=>(Fixed a, Fixed b) { return a.raw_ <=> b.raw_; }

 private:
  static std::int32_t from_double(double d) {
    if (std::isnan(d)) {
      fixed::note_overflow();  // no number: counted, and zero
      return 0;
    }
    const double scaled = std::round(d * static_cast<double>(fixed::kOne));  // the scaling is exact
    if (scaled > static_cast<double>(fixed::kMaxRaw)) return fixed::narrowed(fixed::kMaxRaw + 1);
    if (scaled < static_cast<double>(fixed::kMinRaw)) return fixed::narrowed(fixed::kMinRaw - 1);
    return static_cast<std::int32_t>(scaled);
  }

  std::int32_t raw_;
};

using FixedRound = Fixed<FixedHalving::round>;
using FixedTrunc = Fixed<FixedHalving::truncate>;

}  // namespace fb76
