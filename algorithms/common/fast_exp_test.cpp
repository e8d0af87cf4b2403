#include "fast_exp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace umvr {
namespace {

// Distance in units in the last place between two positive doubles (adjacent doubles: 1).
double ulps(double a, double b) {
  const auto ia = std::bit_cast<std::int64_t>(a), ib = std::bit_cast<std::int64_t>(b);
  return double(ia > ib ? ia - ib : ib - ia);
}

// The error of a double against a long double reference, in ULPs of the double's binade.
double ulpsAgainst(double a, long double ref) {
  const double spacing = std::nextafter(double(ref), INFINITY) - double(ref);
  return double(std::fabs((long double)a - ref) / spacing);
}

// Every argument a piece can give: -tau D from 1e-300 to the cut at -708, log-uniform (thin
// pieces, where exp is 1 - x), and uniform over [-708, 0] (the reduction's whole range of k).
TEST(FastExp, WithinOneUlpOfLibmAndHalfAnUlpOfLongDouble) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> logMagnitude(std::log(1e-300), std::log(708.0)), uniform(-708.0, 0.0);
  double worstLibm = 0, worstTrue = 0, worstAt = 0;
  int differ = 0;
  const int n = 2'000'000;
  for (int i = 0; i < n; ++i) {
    const double x = i % 2 ? -std::exp(logMagnitude(rng)) : uniform(rng);
    const double e = expNonPositive(x), libm = std::exp(x);
    const double u = ulps(e, libm), t = ulpsAgainst(e, std::exp((long double)x));
    differ += u != 0;
    if (u > worstLibm) worstLibm = u, worstAt = x;
    worstTrue = std::max(worstTrue, t);
  }
  std::printf("expNonPositive: max %.0f ULP from std::exp (at %.17g), %.3f ULP from expl; %.4f %% of %d differ from std::exp\n",
              worstLibm, worstAt, worstTrue, 100.0 * differ / n, n);
  EXPECT_LE(worstLibm, 1.0);
  EXPECT_LE(worstTrue, 0.52);
}

// The reduction's edges: k = 0 (|x| < ln 2 / 256), each table entry j at its own k, and the
// binade steps where k / 128 is an integer.
TEST(FastExp, WithinOneUlpAtTableEntriesAndBinadeSteps) {
  EXPECT_EQ(expNonPositive(0.0), 1.0);
  EXPECT_EQ(expNonPositive(-0.0), 1.0);
  EXPECT_EQ(expNonPositive(-1e-300), 1.0);
  EXPECT_EQ(expNonPositive(-0x1p-54), 1.0);  // 1 - 2^-54 rounds to 1 (to even)
  EXPECT_EQ(expNonPositive(-0x1p-53), std::exp(-0x1p-53));
  for (int k = 0; k >= -130'000; k -= 127) {
    const double x = k * std::log(2.0) / 128;
    EXPECT_LE(ulps(expNonPositive(x), std::exp(x)), 1.0) << "x = " << x;
  }
  for (int e = 0; e >= -1021; --e)  // x = e ln 2: exp(x) = 2^e up to the rounding of x
    EXPECT_LE(ulps(expNonPositive(e * std::log(2.0)), std::exp(e * std::log(2.0))), 1.0) << "e = " << e;
}

TEST(FastExp, BelowTheCutIsZeroAndNanStaysNan) {
  EXPECT_GT(expNonPositive(-708.0), 0.0);
  EXPECT_LE(ulps(expNonPositive(-708.0), std::exp(-708.0)), 1.0);
  EXPECT_EQ(expNonPositive(-708.0001), 0.0);
  EXPECT_EQ(expNonPositive(-1e300), 0.0);
  EXPECT_EQ(expNonPositive(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(expNonPositive(std::numeric_limits<double>::quiet_NaN())));
}

// exp is decreasing in -x: a frame's alphas keep the order of their optical depths.
TEST(FastExp, MonotoneOverConsecutiveDoubles) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(-708.0, 0.0);
  for (int i = 0; i < 20000; ++i) {
    double x = uniform(rng);
    double previous = expNonPositive(x);
    for (int s = 0; s < 50; ++s) {
      x = std::nextafter(x, -INFINITY);
      const double e = expNonPositive(x);
      ASSERT_LE(e, previous) << "x = " << x;
      previous = e;
    }
  }
}

}  // namespace
}  // namespace umvr
