// exp(x) for x <= 0, inline: the table integrators' one exponential per piece (alpha =
// 1 - exp(-tau D)). glibc's exp is a call through a wrapper that checks for errno cases (49
// instructions a piece on a VF-Ray frame), and being a call it makes the caller save every
// live floating-point register around it (all are caller-saved on x86-64). This one has no
// branch but the range check.
//
// Method (Tang's table-driven exponential): x = (k / 128) ln 2 + r with |r| <= ln 2 / 256,
// exp(x) = 2^(k / 128) (1 + p(r)), p the degree-5 Taylor polynomial of exp(r) - 1 (dropped
// terms < r^6 / 720 = 5.4e-19), 2^(j / 128) for j = k mod 128 read from a table of 128 values
// with their rounding tails, and 2^floor(k / 128) put into the exponent bits.
//
// Accuracy: measured in fast_exp_test.cpp over 2,000,000 arguments in [-708, 0]: at most 1
// ULP from std::exp (0.066 % of them differ from it at all) and 0.511 ULP from long double
// exp (bound tested 0.52). Below -708 (exp(x) < 3.3e-308, about the smallest normal double) it returns 0;
// NaN gives NaN. Not for x > 0 (the exponent bits would overflow from x > 709).
#pragma once
#include <bit>
#include <cstdint>

namespace umvr {
namespace fast_exp_detail {

inline constexpr int kTableBits = 7;
inline constexpr int kTableSize = 1 << kTableBits;

// 2^(j / 128) as a double (hi) and what it leaves out (lo), for j = 0..127.
struct Exp2Table {
  double hi[kTableSize];
  double lo[kTableSize];
};

// In long double (64-bit significand on x86-64): the Taylor series of exp at j ln 2 / 128 < ln 2
// converges to its rounding in 30 terms, so hi + lo is 2^(j / 128) to about 1e-19 relative.
constexpr Exp2Table makeExp2Table() {
  constexpr long double kLn2 = 0.693147180559945309417232121458176568L;
  Exp2Table t{};
  for (int j = 0; j < kTableSize; ++j) {
    const long double x = j * kLn2 / kTableSize;
    long double term = 1.0L, sum = 1.0L;
    for (int n = 1; n < 30; ++n) {
      term *= x / n;
      sum += term;
    }
    t.hi[j] = double(sum);
    t.lo[j] = double(sum - (long double)t.hi[j]);
  }
  return t;
}

inline constexpr Exp2Table kExp2 = makeExp2Table();

}  // namespace fast_exp_detail

[[gnu::always_inline]] inline double expNonPositive(double x) {
  using namespace fast_exp_detail;
  if (!(x >= -708.0)) return x == x ? 0.0 : x;
  constexpr double kShift = 0x1.8p52;                // x + kShift rounds x to an integer
  constexpr double kInvLn2N = 0x1.71547652b82fep7;   // 128 / ln 2
  constexpr double kLn2HiN = 0x1.62e42fefa0000p-8;   // ln 2 / 128, 36 bits: kd · hi is exact for |k| < 2^17
  constexpr double kLn2LoN = 0x1.cf79abc9e3b3ap-47;  // ln 2 / 128 - hi
  // k = the integer nearest x · 128 / ln 2; x >= -708 keeps it above -2^17
  const double kd = (x * kInvLn2N + kShift) - kShift;
  const std::int64_t k = std::int64_t(kd);
  const double r = (x - kd * kLn2HiN) - kd * kLn2LoN;
  const double p = r + r * r * (0.5 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120))));
  const int j = int(k & (kTableSize - 1));
  // 2^floor(k / 128) (an arithmetic shift): at least 2^-1022, a normal double, for x >= -708
  const std::uint64_t exponent = std::uint64_t(k >> kTableBits) << 52;
  const double scale = std::bit_cast<double>(std::bit_cast<std::uint64_t>(1.0) + exponent);
  const double t = kExp2.hi[j];
  return scale * (t + (t * p + kExp2.lo[j]));
}

}  // namespace umvr
