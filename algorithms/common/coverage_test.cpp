#include "coverage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace umvr {
namespace {

using Pixels = std::vector<std::pair<int, int>>;

struct Tri {
  std::uint32_t id[3];
  P2 p[3];
};

// Every pixel of r where triangleHitOriented says covered, row-major: the decision
// TriangleCoverage must reproduce, with the same degenerate events.
Pixels bruteForce(const Tri& t, int area, const PixelRange& r, std::uint64_t& degenerate) {
  Pixels out;
  for (int j = r.j0; j <= r.j1; ++j)
    for (int i = r.i0; i <= r.i1; ++i)
      if (triangleHitOriented(t.id[0], t.p[0], t.id[1], t.p[1], t.id[2], t.p[2], area, Camera::pixelCenter(i, j),
                              degenerate))
        out.push_back({i, j});
  return out;
}

struct Compared {
  int triangles = 0, covered = 0, degenerate = 0;
};

void expectSameAsBruteForce(const Tri& t, const PixelRange& r, Compared& seen) {
  const int area = orient2dSign(t.p[0], t.p[1], t.p[2]);
  if (area == 0) return;
  std::uint64_t degExpected = 0, degGot = 0;
  const Pixels expected = bruteForce(t, area, r, degExpected);
  Pixels got;
  TriangleCoverage(t.id[0], t.p[0], t.id[1], t.p[1], t.id[2], t.p[2], area).forEach(r, degGot, [&](int i, int j) {
    got.push_back({i, j});
  });
  ASSERT_EQ(got, expected) << "triangle (" << t.p[0].u << ", " << t.p[0].v << ") (" << t.p[1].u << ", " << t.p[1].v
                           << ") (" << t.p[2].u << ", " << t.p[2].v << ")";
  ASSERT_EQ(degGot, degExpected);
  ++seen.triangles;
  seen.covered += !expected.empty();
  seen.degenerate += degExpected > 0;
}

const PixelRange kScreen{0, 47, 0, 47};

// n triangles drawn by make(rng), each compared with the brute force.
template <class Make>
Compared compareMany(std::uint64_t seed, int n, Make&& make) {
  std::mt19937_64 rng(seed);
  Compared seen;
  for (int k = 0; k < n; ++k) expectSameAsBruteForce(make(rng), kScreen, seen);
  return seen;
}

TEST(TriangleCoverage, SameAsThePredicateOnRandomTriangles) {
  std::uniform_real_distribution<double> coord(-4.0, 52.0);
  std::uniform_int_distribution<std::uint32_t> id(0, 1000);
  const Compared seen = compareMany(7, 3000, [&](std::mt19937_64& rng) {
    return Tri{{id(rng), id(rng), id(rng)}, {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}}};
  });
  EXPECT_GT(seen.covered, 2000);
}

TEST(TriangleCoverage, SameAsThePredicateThroughPixelCentres) {
  // Vertices on a half-pixel lattice: edges through pixel centres, horizontal edges along
  // pixel rows, vertices on centres; every determinant that is zero takes the perturbation.
  std::uniform_int_distribution<int> half(-4, 100);
  std::uniform_int_distribution<std::uint32_t> id(0, 5);
  const Compared seen = compareMany(11, 4000, [&](std::mt19937_64& rng) {
    Tri t;
    for (int k = 0; k < 3; ++k) t.id[k] = id(rng) * 3 + std::uint32_t(k), t.p[k] = {0.5 * half(rng), 0.5 * half(rng)};
    return t;
  });
  EXPECT_GT(seen.degenerate, 1000);
}

TEST(TriangleCoverage, SameAsThePredicateOnSliversAndExtremeCoordinates) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coord(0.0, 48.0), unit(-1.0, 1.0);
  Compared seen;
  for (int n = 0; n < 2000; ++n) {
    // A sliver: c within a few ulps to 1e-9 of the line a-b, the line often through centres.
    const P2 a{std::floor(coord(rng)) + 0.5, coord(rng)}, b{coord(rng), std::floor(coord(rng)) + 0.5};
    const double s = unit(rng), off = std::ldexp(unit(rng), -int(n % 60) - 10);
    const P2 c{a.u + s * (b.u - a.u) + off, a.v + s * (b.v - a.v) - off};
    expectSameAsBruteForce({{1, 2, 3}, {a, b, c}}, kScreen, seen);
    // Nearly horizontal edges: a slope that overflows (dv subnormal), an edge one ulp off a
    // pixel row, and far-away vertices.
    const double tiny = std::ldexp(1.0, -int(n % 1070));
    expectSameAsBruteForce({{4, 5, 6}, {{-1e150, 0.0}, {1e150, tiny}, {coord(rng), coord(rng)}}}, kScreen, seen);
    const double row = std::floor(coord(rng)) + 0.5;
    expectSameAsBruteForce({{9, 8, 7}, {{coord(rng), row}, {coord(rng), std::nextafter(row, 0.0)}, {coord(rng), 1e18}}},
                           kScreen, seen);
  }
  EXPECT_GT(seen.triangles, 5000);
  EXPECT_GT(seen.covered, 2000);
}

// Faces of a pixel or a few, as most are at 512² on the large meshes, scanned over their own
// pixel box or a box that cuts them (a band or tile): the run's ends at the box's edges, rows
// the face misses, and crossings next to a centre, on the plain path and the general one.
TEST(TriangleCoverage, SameAsThePredicateOnSmallFacesInTheirBoxes) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> where(2.0, 40.0), size(-3.0, 3.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> cut(-2, 2);
  Compared seen;
  int plain = 0, plainHorizontal = 0, general = 0;
  for (int n = 0; n < 20000; ++n) {
    P2 a{where(rng), where(rng)};
    // Every fourth face has a vertex on a pixel centre's row or column, or an edge through one.
    P2 b{a.u + size(rng), a.v + size(rng)}, c{a.u + size(rng), a.v + size(rng)};
    if (n % 4 == 1) b.u = std::floor(b.u) + 0.5;
    if (n % 4 == 2) c = {2 * b.u - a.u, 2 * b.v - a.v};
    if (n % 4 == 3) c.v = std::floor(c.v) + 0.5 + (unit(rng) < 0.5 ? 1e-15 : 0.0);
    // And every eighth a horizontal edge (the general path), half of them along a centres' row.
    if (n % 8 == 3) a.v = c.v;
    if (n % 8 == 7) a.v = c.v = std::floor(c.v) + 0.5;
    // And every sixteenth an edge so nearly horizontal that its crossing cannot be bounded
    // over the box: the general path for every row.
    if (n % 16 == 5) c.v = a.v + 1e-15 * (1 + std::abs(a.v));
    const Tri t{{std::uint32_t(n % 7), std::uint32_t(n % 7 + 7), std::uint32_t(n % 5 + 20)}, {a, b, c}};
    PixelRange box;
    if (!pixelRange(std::min({a.u, b.u, c.u}), std::max({a.u, b.u, c.u}), std::min({a.v, b.v, c.v}),
                    std::max({a.v, b.v, c.v}), 48, 48, box))
      continue;
    if (n % 3 == 0) box = {box.i0 + cut(rng), box.i1 + cut(rng), box.j0 + cut(rng), box.j1 + cut(rng)};
    if (box.i0 > box.i1 || box.j0 > box.j1) continue;
    const int area = orient2dSign(a, b, c);
    if (area != 0) {
      const TriangleCoverage::Edges e(TriangleCoverage(0, a, 1, b, 2, c, area), box);
      plain += e.plain && !e.horizontal, plainHorizontal += e.plain && e.horizontal, general += !e.plain;
    }
    expectSameAsBruteForce(t, box, seen);
  }
  EXPECT_GT(seen.triangles, 15000);
  EXPECT_GT(seen.covered, 8000);
  EXPECT_GT(plain, 8000);
  EXPECT_GT(plainHorizontal, 1000);
  EXPECT_GT(general, 500);
}

TEST(TriangleCoverage, KeepFiltersBeforeTheExactTest) {
  // Vertices on pixel centres and edges through them: the exact test meets zero determinants.
  // Only the pixels keep accepts are visited, and only their degenerate events are counted.
  std::uniform_int_distribution<int> half(-4, 100);
  std::mt19937_64 rng(17);
  int withDegenerate = 0, rejectedDegenerate = 0;
  for (int n = 0; n < 2000; ++n) {
    Tri t{{3, 1, 2}, {}};
    for (int k = 0; k < 3; ++k) t.p[k] = {0.5 * half(rng), 0.5 * half(rng)};
    const int area = orient2dSign(t.p[0], t.p[1], t.p[2]);
    if (area == 0) continue;
    auto keep = [](int i, int j) { return (i + 2 * j) % 3 != 0; };
    Pixels expected;
    std::uint64_t degExpected = 0, degAll = 0;
    for (int j = kScreen.j0; j <= kScreen.j1; ++j)
      for (int i = kScreen.i0; i <= kScreen.i1; ++i)
        if (keep(i, j) && triangleHitOriented(t.id[0], t.p[0], t.id[1], t.p[1], t.id[2], t.p[2], area,
                                              Camera::pixelCenter(i, j), degExpected))
          expected.push_back({i, j});
    bruteForce(t, area, kScreen, degAll);
    Pixels got;
    std::uint64_t degGot = 0;
    TriangleCoverage(t.id[0], t.p[0], t.id[1], t.p[1], t.id[2], t.p[2], area)
        .forEach(kScreen, degGot, keep, [&](int i, int j) { got.push_back({i, j}); });
    ASSERT_EQ(got, expected);
    ASSERT_EQ(degGot, degExpected);
    withDegenerate += degExpected > 0;
    rejectedDegenerate += degAll > degExpected;
  }
  EXPECT_GT(withDegenerate, 300);
  EXPECT_GT(rejectedDegenerate, 300);  // the filter order is observable
}

TEST(TriangleCoverage, OnlyPixelsNearAnEdgeTakeTheExactTest) {
  // A generic triangle: most rows have no test run at all (the point of the helper).
  const TriangleCoverage t(0, {3.3, 2.1}, 1, {40.7, 9.9}, 2, {12.2, 44.6}, orient2dSign({3.3, 2.1}, {40.7, 9.9}, {12.2, 44.6}));
  int tested = 0, covered = 0;
  const TriangleCoverage::Edges edges(t, {0, 47, 0, 47});
  for (int j = 0; j < 48; ++j) {
    const TriangleCoverage::RowSpans row = t.spans(edges, j);
    for (int k = 0; k < row.count; ++k)
      (row.span[k].test ? tested : covered) += row.span[k].i1 - row.span[k].i0 + 1;
  }
  EXPECT_GT(covered, 500);
  EXPECT_LE(tested, 3);
}

TEST(TriangleCoverage, RowsBoundTheirOwnCrossingWhereTheBoxBoundIsNotSmall) {
  // A nearly horizontal edge (slope 1e14): over the whole box its crossing's bound is not small,
  // but on the rows next to it the crossing is near enough to bound, and those rows are
  // decided without the exact test; the coverage is still the predicate's everywhere.
  const P2 a{2.2, 20.3}, b{40.7, 20.3 + 38.5e-14}, c{21.1, 46.6};
  const Tri t{{0, 1, 2}, {a, b, c}};
  Compared seen;
  expectSameAsBruteForce(t, kScreen, seen);
  EXPECT_EQ(seen.covered, 1);
  const TriangleCoverage coverage(0, a, 1, b, 2, c, orient2dSign(a, b, c));
  const TriangleCoverage::Edges edges(coverage, kScreen);
  EXPECT_FALSE(edges.bound[0] < 0.25);
  const TriangleCoverage::RowSpans row = coverage.spans(edges, 21);  // v = 21.5: q = 1.2e14
  int tested = 0, covered = 0;
  for (int k = 0; k < row.count; ++k) (row.span[k].test ? tested : covered) += row.span[k].i1 - row.span[k].i0 + 1;
  EXPECT_GT(covered, 0);
  EXPECT_LE(tested, 2);
}

}  // namespace
}  // namespace umvr
