#pragma once

// Logarithm, exponential and power written without branches or calls, so that a loop over
// structure-of-arrays data that uses them vectorises (libm's pow is a call per element). Each is
// within the units in the last place it states over its range; the unit tests compare them with
// libm there. The reductions are the textbook ones (Muller,
// Elementary Functions, 3rd ed., 2016, ch. 11): x = 2^k m with m in [sqrt(1/2), sqrt(2)) and
// log m = 2 atanh((m - 1) / (m + 1)) as its series; e^y = 2^k e^r with |r| <= ln(2) / 2 and e^r
// as its Taylor series.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace riser {
namespace branch_free {

inline constexpr double kLn2High = 0x1.62e42fefa3800p-1;  // ln 2 to 43 bits: k ln2_high is exact
inline constexpr double kLn2Low = 0x1.ef35793c76730p-45;  // ln 2 - kLn2High
inline constexpr double kRoundingShift = 0x1.8p52;        // adding it rounds to an integer

// 2 atanh(s) = 2 s sum s^(2j) / (2j + 1): the coefficients 1/23 .. 1/3 of the sum after its 1,
// in s^2, highest first; the terms after s^22 are below 2^-56 of the sum.
inline constexpr std::array<double, 11> kAtanhSeries = {
    1.0 / 23.0, 1.0 / 21.0, 1.0 / 19.0, 1.0 / 17.0, 1.0 / 15.0, 1.0 / 13.0,
    1.0 / 11.0, 1.0 / 9.0,  1.0 / 7.0,  1.0 / 5.0,  1.0 / 3.0};
// e^r = 1 + r + r^2 sum r^j / (j + 2)!: the coefficients 1/13! .. 1/2! of the sum, highest
// first; the rest is below 2^-55 of e^r for |r| <= 0.347.
inline constexpr std::array<double, 12> kExpSeries = {
    1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
    1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,     1.0 / 720.0,
    1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,        0.5};

// The polynomial with these coefficients (highest power first) at x, by Horner's rule.
template <std::size_t N>
constexpr double horner(double x, const std::array<double, N>& coefficients) {
  double value = coefficients[0];
  for (std::size_t k = 1; k < N; ++k)
    value = value * x + coefficients[k];
  return value;
}

}  // namespace branch_free

// ln x for a positive normal x (within 2 ulp); 0 and subnormals are the caller's to avoid.
inline double log_of_positive(double x) {
  using namespace branch_free;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  // The biased exponent as a double, through the bits of 2^52 + e (no integer to double
  // conversion, which the baseline x86-64 has no vector instruction for).
  const double biased_exponent =
      std::bit_cast<double>((bits >> 52) | 0x4330000000000000ULL) - 0x1p52;
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  const bool high = m > 0x1.6a09e667f3bcdp0;  // sqrt(2)
  m = high ? 0.5 * m : m;
  const double k = biased_exponent - 1023.0 + (high ? 1.0 : 0.0);
  const double s = (m - 1.0) / (m + 1.0);  // |s| <= 0.1716, s^2 <= 0.0295
  const double s2 = s * s;
  const double log_m = 2.0 * s + 2.0 * s * s2 * horner(s2, kAtanhSeries);
  return k * kLn2High + (log_m + k * kLn2Low);
}

// e^y for y in [-700, 700] (within 2 ulp); below -700 it is 0, which is what the callers need
// of a vanishing power.
inline double exp_of_bounded(double y) {
  using namespace branch_free;
  const double shifted = y * 0x1.71547652b82fep0 + kRoundingShift;  // y / ln 2 + 1.5 2^52
  const double k = shifted - kRoundingShift;                        // round(y / ln 2)
  const double r = (y - k * kLn2High) - k * kLn2Low;                // |r| <= 0.347
  const double exp_r = 1.0 + r + r * r * horner(r, kExpSeries);
  // 2^k from the low bits of `shifted`, which hold k as a two's-complement integer.
  const std::uint64_t power_bits = (std::bit_cast<std::uint64_t>(shifted) + 1023ULL) << 52;
  const double value = exp_r * std::bit_cast<double>(power_bits);
  return y < -700.0 ? 0.0 : value;
}

// x^a for a > 0 and x >= 0 with a ln x <= 700, within 2 + 2 |a ln x| ulp: the rounding of
// a ln x to a double is what the exponential then magnifies (libm's pow carries it in extended
// precision; a drag needs no more than 1e-14). x below 2^-1022 (0 and the subnormals) gives 0,
// and a NaN stays NaN.
inline double power_of_nonnegative(double x, double a) {
  const bool normal = x > 0x1p-1022;
  const double value = exp_of_bounded(a * log_of_positive(normal ? x : 1.0));
  return normal ? value : (x <= 0x1p-1022 ? 0.0 : x);
}

}  // namespace riser
