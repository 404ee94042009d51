// DEC F_floating as the PDP-11/45's FP11 computes it (docs/fp11-arithmetic.md): sign and
// magnitude, an 8-bit exponent in excess 128, a 24-bit fraction in [1/2, 1) whose leading 1 is
// not stored; no infinities, NaNs or denormals. Every result is formed exactly (the sticky bit
// keeps what an alignment shifts out) and then rounded once, by the FT bit: FT = 0 adds half a
// unit in the last place to the magnitude and chops (ties away from zero), FT = 1 chops.
// A result under 2^-128 is an exact zero, a result over the largest number is an overflow:
// counted (fp11_errors()) and stored as zero, as the FP11 does with its overflow trap disabled.
//
// Integer arithmetic only: the host's float has other rounding, denormals and exponent range.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace fb76 {

enum class Fp11Rounding { round, chop };  // the FP11's FT bit: 0 and 1

// Exceptional results, counted per thread since the thread's counts were last read.
struct Fp11Errors {
  std::uint64_t overflows = 0;       // magnitude over (1 - 2^-24) 2^127: stored as 0
  std::uint64_t underflows = 0;      // magnitude under 2^-128: stored as 0 (not an error on the FP11)
  std::uint64_t divisions_by_zero = 0;
  std::uint64_t bad_operands = 0;    // a host infinity or NaN converted, a negative square root
  // Of the fixed-point net (renderer/fixed_point.hpp): a result out of its range, saturated.
  std::uint64_t fixed_overflows = 0;
  std::uint64_t errors() const { return overflows + divisions_by_zero + bad_operands + fixed_overflows; }
  Fp11Errors& operator+=(const Fp11Errors& o) {
    overflows += o.overflows, underflows += o.underflows, divisions_by_zero += o.divisions_by_zero;
    bad_operands += o.bad_operands, fixed_overflows += o.fixed_overflows;
    return *this;
  }
};
Fp11Errors& fp11_errors();  // this thread's

namespace fp11 {

inline constexpr std::uint32_t kSignBit = 0x80000000u;
inline constexpr std::uint32_t kFractionMask = 0x007fffffu;  // the 23 stored fraction bits
inline constexpr std::uint32_t kHiddenBit = 0x00800000u;
inline constexpr int kExcess = 128;

enum class Status { exact_or_rounded, overflow, underflow, divide_by_zero, bad_operand };
void note(Status s);  // counts it in fp11_errors()

struct Result {
  std::uint32_t bits;
  Status status = Status::exact_or_rounded;
};

// The value (-1)^negative * m * 2^scale, m > 0, rounded to F. When the exact value is not an
// integer multiple of 2^scale, the caller has set m's lowest bit (the sticky bit) and m has at
// least two bits below the rounding point, so that the rounding sees every bit it needs.
template <Fp11Rounding R>
constexpr Result pack(bool negative, std::uint64_t m, int scale) {
  int shift = static_cast<int>(std::bit_width(m)) - 24;  // bits below the 24-bit fraction
  std::uint64_t kept = shift > 0 ? m >> shift : m << -shift;
  if (shift > 0 && R == Fp11Rounding::round && (m & (std::uint64_t{1} << (shift - 1))) != 0) {
    ++kept;  // half a unit added, then chopped: the carry may ripple to a 25th bit
    if (kept == std::uint64_t{1} << 24) kept >>= 1, ++shift;
  }
  // m 2^scale = (kept / 2^24) 2^(scale + shift + 24): the exponent field, excess 128.
  const int e = scale + shift + 24 + kExcess;
  if (e > 255) return {0, Status::overflow};
  if (e < 1) return {0, Status::underflow};
  return {(negative ? kSignBit : 0u) | static_cast<std::uint32_t>(e) << 23 |
              (static_cast<std::uint32_t>(kept) & kFractionMask)};
}

// A nonzero F as fraction * 2^scale, fraction a 24-bit integer with its leading 1.
struct Unpacked {
  bool negative;
  std::uint64_t fraction;
  int scale;
};
constexpr int exponent_field(std::uint32_t b) { return static_cast<int>((b >> 23) & 0xff); }
constexpr Unpacked unpack(std::uint32_t b) {
  return {(b & kSignBit) != 0, (b & kFractionMask) | kHiddenBit, exponent_field(b) - kExcess - 24};
}

template <Fp11Rounding R>
constexpr Result from_double(double d) {
  const auto bits = std::bit_cast<std::uint64_t>(d);
  const bool negative = (bits >> 63) != 0;
  const int e = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (e == 0x7ff) return {0, Status::bad_operand};
  if (e == 0 && mantissa == 0) return {0};
  if (e == 0) return pack<R>(negative, mantissa, -1074);
  return pack<R>(negative, mantissa | std::uint64_t{1} << 52, e - 1075);
}

constexpr double to_double(std::uint32_t b) {
  if (exponent_field(b) == 0) return 0.0;  // zero (and the FP11's "dirty zero": any fraction)
  // 0.1f x 2^(e-128) = 1.f x 2^(e-129): the double's exponent field is e - 129 + 1023.
  const std::uint64_t sign = static_cast<std::uint64_t>(b & kSignBit) << 32;
  const std::uint64_t exponent = static_cast<std::uint64_t>(exponent_field(b) + 894) << 52;
  return std::bit_cast<double>(sign | exponent | static_cast<std::uint64_t>(b & kFractionMask) << 29);
}

template <Fp11Rounding R>
constexpr Result add(std::uint32_t a, std::uint32_t b) {
  if (exponent_field(a) == 0) return {exponent_field(b) == 0 ? 0u : b};
  if (exponent_field(b) == 0) return {a};
  Unpacked x = unpack(a), y = unpack(b);
  if (y.scale > x.scale || (y.scale == x.scale && y.fraction > x.fraction)) std::swap(x, y);
  // Both fractions 32 bits up, so an alignment by up to 32 loses nothing; beyond, a sticky bit.
  const std::uint64_t mx = x.fraction << 32;
  std::uint64_t my = y.fraction << 32;
  const int d = x.scale - y.scale;
  if (d >= 64) {
    my = 1;
  } else if (d > 0) {
    const bool sticky = (my & ((std::uint64_t{1} << d) - 1)) != 0;
    my = (my >> d) | (sticky ? 1u : 0u);
  }
  const std::uint64_t m = x.negative == y.negative ? mx + my : mx - my;
  if (m == 0) return {0};
  return pack<R>(x.negative, m, x.scale - 32);
}

template <Fp11Rounding R>
constexpr Result multiply(std::uint32_t a, std::uint32_t b) {
  if (exponent_field(a) == 0 || exponent_field(b) == 0) return {0};
  const Unpacked x = unpack(a), y = unpack(b);
  return pack<R>(x.negative != y.negative, x.fraction * y.fraction, x.scale + y.scale);  // 48 bits, exact
}

template <Fp11Rounding R>
constexpr Result divide(std::uint32_t a, std::uint32_t b) {
  if (exponent_field(b) == 0) return {0, Status::divide_by_zero};
  if (exponent_field(a) == 0) return {0};
  const Unpacked x = unpack(a), y = unpack(b);
  const std::uint64_t numerator = x.fraction << 40;  // a quotient of 40 or 41 bits
  const std::uint64_t q = numerator / y.fraction;
  const bool sticky = q * y.fraction != numerator;
  return pack<R>(x.negative != y.negative, q | (sticky ? 1u : 0u), x.scale - 40 - y.scale);
}

constexpr std::uint64_t integer_sqrt(std::uint64_t n) {
  std::uint64_t r = 0;
  for (std::uint64_t bit = std::uint64_t{1} << 62; bit != 0; bit >>= 2) {
    if (n >= r + bit) {
      n -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
  }
  return r;
}

// The FP11 has no square root: the library's, correctly rounded in the same way.
template <Fp11Rounding R>
constexpr Result square_root(std::uint32_t a) {
  if (exponent_field(a) == 0) return {0};
  if ((a & kSignBit) != 0) return {0, Status::bad_operand};
  Unpacked x = unpack(a);
  if ((x.scale & 1) != 0) x.fraction <<= 1, --x.scale;
  const std::uint64_t n = x.fraction << 38;  // 61 or 62 bits: a root of 31 bits
  const std::uint64_t r = integer_sqrt(n);
  return pack<R>(false, r | (r * r != n ? 1u : 0u), (x.scale - 38) / 2);
}

}  // namespace fp11

template <Fp11Rounding R>
class Fp11Float {
 public:
  Fp11Float() = default;  // trivial, as GLM's vectors need: uninitialized like a float
  // Host numbers convert as the FP11 loads a constant: rounded (or chopped) to F.
  template <class T>
    requires std::is_arithmetic_v<T>
  constexpr Fp11Float(T v) : bits_(checked(fp11::from_double<R>(static_cast<double>(v)))) {}  // NOLINT: implicit

  static constexpr Fp11Float from_bits(std::uint32_t b) { return Fp11Float(Bits{}, b); }
  constexpr std::uint32_t bits() const { return bits_; }
  // The two 16-bit words as the PDP-11 stores them: the high word (sign, exponent, top 7
  // fraction bits) at the lower address.
  constexpr std::uint16_t high_word() const { return static_cast<std::uint16_t>(bits_ >> 16); }
  constexpr std::uint16_t low_word() const { return static_cast<std::uint16_t>(bits_); }

  explicit constexpr operator double() const { return fp11::to_double(bits_); }
  explicit constexpr operator float() const { return static_cast<float>(fp11::to_double(bits_)); }
  explicit constexpr operator int() const { return static_cast<int>(fp11::to_double(bits_)); }  // chops

  friend constexpr Fp11Float operator+(Fp11Float a, Fp11Float b) { return make(fp11::add<R>(a.bits_, b.bits_)); }
  friend constexpr Fp11Float operator-(Fp11Float a, Fp11Float b) { return a + -b; }
  friend constexpr Fp11Float operator*(Fp11Float a, Fp11Float b) { return make(fp11::multiply<R>(a.bits_, b.bits_)); }
  friend constexpr Fp11Float operator/(Fp11Float a, Fp11Float b) { return make(fp11::divide<R>(a.bits_, b.bits_)); }
  constexpr Fp11Float operator-() const { return from_bits(is_zero() ? 0u : bits_ ^ fp11::kSignBit); }
  constexpr Fp11Float operator+() const { return *this; }
  constexpr Fp11Float& operator+=(Fp11Float b) { return *this = *this + b; }
  constexpr Fp11Float& operator-=(Fp11Float b) { return *this = *this - b; }
  constexpr Fp11Float& operator*=(Fp11Float b) { return *this = *this * b; }
  constexpr Fp11Float& operator/=(Fp11Float b) { return *this = *this / b; }

  // Compares are exact (the FP11's CMPF): the values as doubles are exact.
  friend constexpr bool operator==(Fp11Float a, Fp11Float b) { return double(a) == double(b); }
  friend constexpr auto operator<=>(Fp11Float a, Fp11Float b) { return double(a) <=> double(b); }

  // Found by argument-dependent lookup, as the renderer calls them unqualified (real.hpp).
  friend constexpr Fp11Float abs(Fp11Float a) { return from_bits(a.bits_ & ~fp11::kSignBit); }
  friend constexpr Fp11Float sqrt(Fp11Float a) { return make(fp11::square_root<R>(a.bits_)); }
  // Exact: every integer of an F's magnitude or less fits in 24 bits, and so in F.
  friend Fp11Float floor(Fp11Float a) { return Fp11Float(std::floor(double(a))); }
  friend Fp11Float ceil(Fp11Float a) { return Fp11Float(std::ceil(double(a))); }

  constexpr bool is_zero() const { return fp11::exponent_field(bits_) == 0; }

 private:
  struct Bits {};
  constexpr Fp11Float(Bits, std::uint32_t b) : bits_(b) {}
  static constexpr std::uint32_t checked(fp11::Result r) {
    if (r.status != fp11::Status::exact_or_rounded && !std::is_constant_evaluated()) fp11::note(r.status);
    return r.bits;
  }
  static constexpr Fp11Float make(fp11::Result r) { return from_bits(checked(r)); }

  std::uint32_t bits_;
};

using Fp11Round = Fp11Float<Fp11Rounding::round>;
using Fp11Chop = Fp11Float<Fp11Rounding::chop>;

}  // namespace fb76

template <fb76::Fp11Rounding R>
class std::numeric_limits<fb76::Fp11Float<R>> {
  using F = fb76::Fp11Float<R>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = false;
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr bool is_iec559 = false;
  static constexpr bool is_bounded = true;
  static constexpr int radix = 2;
  static constexpr int digits = 24;
  static constexpr int min_exponent = -127;  // 0.5 x 2^-127, as frexp counts
  static constexpr int max_exponent = 127;
  static constexpr std::float_round_style round_style =
      R == fb76::Fp11Rounding::round ? std::round_to_nearest : std::round_toward_zero;
  static constexpr F min() noexcept { return F::from_bits(0x00800000u); }      // 2^-128
  static constexpr F max() noexcept { return F::from_bits(0x7fffffffu); }      // (1 - 2^-24) 2^127
  static constexpr F lowest() noexcept { return F::from_bits(0xffffffffu); }
  static constexpr F epsilon() noexcept { return F::from_bits(0x35000000u); }  // 2^-23
};
