// ZSweep's pixel lists on their own: units inserted in any order (crossing block boundaries,
// shifting full blocks) must composite exactly as the same units inserted front to back.
#include "pixel_lists.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../common/transfer_function.h"

namespace umvr::zsweep {
namespace {

struct TestUnit {
  std::uint32_t pixel;
  double depth, scalar;
  int kind;
  unsigned role;
  int epoch;  // the flush before which it is inserted
};

// The last flush before which a unit of this depth can be inserted: the first one deeper than it
// (the sweep projects a face before its depth is composited).
int lastEpoch(double depth, const std::vector<double>& flushDepths) {
  return int(std::upper_bound(flushDepths.begin(), flushDepths.end(), depth) - flushDepths.begin());
}

// Units of `pixels` pixels, each pixel's ray entering at its shallowest unit and leaving at its
// deepest; depths tie only between units of different roles (whose order the lists fix).
std::vector<TestUnit> makeUnits(std::uint32_t pixels, int perPixel, const std::vector<double>& flushDepths,
                                std::mt19937& rng) {
  std::uniform_real_distribution<double> depth(0.0, 10.0), scalar(0.0, 1.0);
  std::vector<TestUnit> units;
  for (std::uint32_t p = 0; p < pixels; ++p) {
    std::vector<TestUnit> ray;
    while (int(ray.size()) < perPixel) {
      const double d = depth(rng);
      if (rng() % 4 != 0) {
        ray.push_back({p, d, scalar(rng), 0, kUnitEnds | kUnitStarts, 0});
        continue;
      }
      // A tie: a face that ends a segment, one of a flat cell and one that starts the next.
      for (unsigned role : {unsigned(kUnitEnds), 0u, unsigned(kUnitStarts)}) ray.push_back({p, d, scalar(rng), 0, role, 0});
    }
    auto [lo, hi] = std::minmax_element(ray.begin(), ray.end(),
                                        [](const TestUnit& a, const TestUnit& b) { return a.depth < b.depth; });
    lo->kind = 1, hi->kind = -1;
    for (TestUnit& u : ray) u.epoch = int(rng() % unsigned(lastEpoch(u.depth, flushDepths) + 1));
    units.insert(units.end(), ray.begin(), ray.end());
  }
  return units;
}

std::vector<float> composite(std::vector<TestUnit> units, const std::vector<double>& flushDepths, bool shuffled,
                             const Integrator& integrator, std::mt19937& rng, std::uint32_t pixels,
                             std::uint32_t& maxLength) {
  if (shuffled) {
    std::shuffle(units.begin(), units.end(), rng);
  } else {
    // Front to back within each pixel, each unit as late as it can come: every insertion is an
    // append (a later flush interval holds only deeper units).
    for (TestUnit& u : units) u.epoch = lastEpoch(u.depth, flushDepths);
    std::stable_sort(units.begin(), units.end(), [](const TestUnit& a, const TestUnit& b) {
      auto rank = [](unsigned role) { return (role & kUnitEnds) ? 0 : ((role & kUnitStarts) ? 2 : 1); };
      return a.depth < b.depth || (a.depth == b.depth && rank(a.role) < rank(b.role));
    });
  }
  std::stable_sort(units.begin(), units.end(), [](const TestUnit& a, const TestUnit& b) { return a.epoch < b.epoch; });
  CountingResource memory;
  PixelLists lists(memory);
  lists.begin(pixels);
  std::vector<float> rgba(4 * std::size_t(pixels), 0.0f);
  FrameStats stats;
  std::size_t next = 0;
  for (int epoch = 0; epoch <= int(flushDepths.size()); ++epoch) {
    for (; next < units.size() && units[next].epoch == epoch; ++next) {
      const TestUnit& u = units[next];
      lists.insert(u.pixel, u.depth, u.scalar, u.kind, u.role);
    }
    lists.flush(epoch < int(flushDepths.size()) ? flushDepths[std::size_t(epoch)] : INFINITY, integrator,
                rgba.data(), stats);
  }
  EXPECT_EQ(lists.unitsInserted(), units.size());
  maxLength = lists.maxLength();
  return rgba;
}

TEST(PixelLists, AnyInsertionOrderCompositesAsFrontToBack) {
  std::mt19937 rng(7);
  const std::vector<double> flushDepths = {2.0, 4.5, 5.0, 8.0};
  const Integrator integrator(IntegratorKind::Psi1024, TransferFunction::preset("default", 0.0, 1.0, 10.0));
  for (int perPixel : {1, 2, 5, 6, 7, 13, 40}) {
    SCOPED_TRACE(perPixel);
    const std::uint32_t pixels = 37;
    const std::vector<TestUnit> units = makeUnits(pixels, perPixel, flushDepths, rng);
    std::uint32_t maxSorted = 0, maxShuffled = 0;
    const std::vector<float> sorted = composite(units, flushDepths, false, integrator, rng, pixels, maxSorted);
    int coloured = 0;
    for (std::uint32_t p = 0; p < pixels; ++p) coloured += sorted[4 * p + 3] > 0.0f;
    if (perPixel >= 5) {
      EXPECT_GT(coloured, int(pixels) / 2);  // the comparison below is not of empty images
    }
    std::uint32_t maxFirstRound = 0;
    for (int round = 0; round < 5; ++round) {
      const std::vector<float> shuffled = composite(units, flushDepths, true, integrator, rng, pixels, maxShuffled);
      ASSERT_EQ(shuffled, sorted) << "round " << round;
      // The same units between the same flushes, in another order: as many held at once.
      if (round == 0) maxFirstRound = maxShuffled;
      EXPECT_EQ(maxShuffled, maxFirstRound);
    }
    EXPECT_GE(maxFirstRound, maxSorted);  // inserted early, units wait longer
  }
}

TEST(RoundUpToFloat, IsTheLeastFloatAtOrAbove) {
  // Against std::nextafter on doubles near floats of every sign and scale, zeros, subnormals
  // and the largest float.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::vector<double> values{0.0, -0.0, 1e-320, -1e-320, 1e-45, -1e-45, double(std::numeric_limits<float>::max()),
                             -double(std::numeric_limits<float>::max()), 1.0, -1.0};
  for (int n = 0; n < 20000; ++n) values.push_back(std::ldexp(mantissa(rng), int(rng() % 300) - 150));
  int roundedDown = 0;
  for (const double d : values) {
    const float f = float(d);
    const float expected = double(f) < d ? std::nextafter(f, INFINITY) : f;
    const float got = roundUpToFloat(d);
    ASSERT_EQ(std::signbit(got), std::signbit(expected)) << d;
    ASSERT_EQ(got, expected) << d;
    ASSERT_GE(double(got), d) << d;
    roundedDown += double(f) < d;
  }
  EXPECT_GT(roundedDown, 5000);
}

}  // namespace
}  // namespace umvr::zsweep
