// The pixel box of a projected face (pixelRange) and its libm-free rounding, against the
// std::floor / std::ceil formulas they replace, on values where rounding is decided: exact
// integers and half-integers, their neighbouring doubles, far outside the image, infinities
// and NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "view.h"

namespace umvr {
namespace {

std::vector<double> hardValues() {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = {-inf, inf, nan, -1e300, 1e300, -3e9, 3e9, -0.0, 0.0, 1e-300, -1e-300};
  for (int k = -3; k <= 40; ++k)
    for (double x : {double(k), k + 0.5})
      v.insert(v.end(), {x, std::nextafter(x, -inf), std::nextafter(x, inf)});
  return v;
}

TEST(ClampedRounding, AgreesWithFloorAndCeilThenClamp) {
  for (const double x : hardValues())
    for (const auto& [lo, hi] : {std::pair{0, 31}, std::pair{-1, 32}, std::pair{0, 0}, std::pair{5, 6}}) {
      const int floorWant = std::isnan(x) ? lo : int(std::clamp(std::floor(x), double(lo), double(hi)));
      const int ceilWant = std::isnan(x) ? lo : int(std::clamp(std::ceil(x), double(lo), double(hi)));
      EXPECT_EQ(clampedFloor(x, lo, hi), floorWant) << x << " in [" << lo << ", " << hi << "]";
      EXPECT_EQ(clampedCeil(x, lo, hi), ceilWant) << x << " in [" << lo << ", " << hi << "]";
    }
}

// The formula pixelRange had before it avoided libm (stop 12).
bool pixelRangeByLibm(double uLo, double uHi, double vLo, double vHi, int W, int H, PixelRange& out) {
  const double i0 = std::floor(uLo - 0.5), i1 = std::ceil(uHi - 0.5);
  const double j0 = std::floor(vLo - 0.5), j1 = std::ceil(vHi - 0.5);
  if (!(i1 >= 0 && j1 >= 0 && i0 <= W - 1 && j0 <= H - 1)) return false;
  out.i0 = int(std::max(i0, 0.0));
  out.i1 = int(std::min(i1, double(W - 1)));
  out.j0 = int(std::max(j0, 0.0));
  out.j1 = int(std::min(j1, double(H - 1)));
  return out.i0 <= out.i1 && out.j0 <= out.j1;
}

TEST(PixelRange, AgreesWithTheLibmFormula) {
  const std::vector<double> hard = hardValues();
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, hard.size() - 1);
  std::uniform_real_distribution<double> anywhere(-40.0, 80.0);
  int nonEmpty = 0;
  for (int n = 0; n < 300000; ++n) {
    auto value = [&] { return n % 2 ? hard[pick(rng)] : anywhere(rng); };
    double uLo = value(), uHi = value(), vLo = value(), vHi = value();
    if (n % 3 == 0) uHi = uLo + 0.25, vHi = vLo + 2;  // small boxes, as most faces
    const int W = n % 5 == 0 ? 1 : 32, H = n % 7 == 0 ? 1 : 24;
    PixelRange got{}, want{};
    const bool g = pixelRange(uLo, uHi, vLo, vHi, W, H, got), w = pixelRangeByLibm(uLo, uHi, vLo, vHi, W, H, want);
    ASSERT_EQ(g, w) << uLo << " " << uHi << " " << vLo << " " << vHi << " " << W << "x" << H;
    if (!w) continue;
    ++nonEmpty;
    ASSERT_EQ(got.i0, want.i0) << uLo;
    ASSERT_EQ(got.i1, want.i1) << uHi;
    ASSERT_EQ(got.j0, want.j0) << vLo;
    ASSERT_EQ(got.j1, want.j1) << vHi;
  }
  EXPECT_GT(nonEmpty, 30000);  // the comparison ran on boxes that cover pixels
}

}  // namespace
}  // namespace umvr
