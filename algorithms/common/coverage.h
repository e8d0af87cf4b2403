// The pixel centres a projected triangle covers, row by row, with exactly the decision of
// triangleHitOriented (the exact, symbolically perturbed fill rule) at every pixel, for the
// renderers that scan-convert faces. On a row, each edge function is linear in u and changes
// sign at one crossing; the crossing is computed in double with a certified error bound, so
// every pixel centre farther than the bound from all three crossings is decided without a
// predicate (its three edge functions are non-zero, of known sign), and only the pixels within
// the bound of a crossing, or every pixel of a row that runs along an edge, take the exact
// test. The covered pixels, the order they are visited in (row-major), and the degenerate
// events counted are those of calling triangleHitOriented at every pixel of the box.
//
// Everything that does not change from row to row is computed once per face and box (Edges):
// the slopes, the box's bounds as doubles, and each edge's error bound for the whole box,
// which is at least every row's own bound (the same formula on upper bounds of |x|, |q| and
// |dv|, all roundings monotone). A row then costs each edge a product, a sum and a floor.
//
// A row takes one of two paths with the same decisions. The plain path (spans) serves every
// face whose edges all have a small box bound, one of them possibly horizontal: it computes all
// three crossings and the run's ends with max, min and masks, and branches only on whether a
// pixel needs the exact test, which is rare. The general path (spansGeneral) serves the rest:
// the rows along a horizontal edge and the edges whose crossing has no small bound over the
// box. On the large meshes most rows are the first or last of a small face, so whether a row
// is covered, and where, is at random to a branch predictor (results/perf.md, "Stop 21").
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "predicates.h"
#include "view.h"

namespace umvr {

namespace coverage_detail {

inline constexpr double kUnitRoundoff = 1.1102230246251565e-16;  // 2^-53

// Edge kinds: a crossing per row, horizontal (one sign per row, or zero on the edge's own
// row), or a slope that overflowed (every row takes the exact test).
inline constexpr std::uint8_t kCrossing = 0, kHorizontal = 1, kUnsafe = 2;

// x = s.u + slope · (v - s.v), with q = slope · dv, has five roundings (three in the slope):
// |x - exact| is at most u·|x| + 5.01·u·|q|, enlarged so that x ± bound rounds outward as
// well; the last term covers underflow in the slope or the product. A bound that is not small
// (a crossing far away, or not finite) sends the row to the exact test. Monotone in |x|, |q|
// and |dv|, so that it holds for any larger arguments too.
inline double crossingBound(double x, double q, double dv) {
  return 8 * kUnitRoundoff * (std::abs(x) + std::abs(q)) + 1e-290 * (1 + std::abs(dv));
}

// Insertion sort of at most four runs by their first pixel.
template <class Span>
inline void sortByStart(Span* s, int n) {
  for (int k = 1; k < n; ++k)
    for (int m = k; m > 0 && s[m].i0 < s[m - 1].i0; --m) std::swap(s[m], s[m - 1]);
}

}  // namespace coverage_detail

class TriangleCoverage {
 public:
  // The triangle of vertex ids ia, ib, ic at view-space points a, b, c, whose orientation
  // area = orient2dSign(a, b, c) is non-zero.
  TriangleCoverage(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, std::uint32_t ic, P2 c, int area);

  // visit(i, j) for every pixel of r whose centre the triangle covers (triangleHitOriented
  // would return `area`), row by row, left to right; degenerateEvents grows as it would.
  template <class Visit>
  void forEach(const PixelRange& r, std::uint64_t& degenerateEvents, Visit&& visit) const {
    forEach(r, degenerateEvents, [](int, int) { return true; }, visit);
  }

  // The same, restricted to the pixels keep(i, j) accepts; keep is asked before the exact
  // test, so a rejected pixel counts no degenerate event (as when a caller filters first and
  // then calls the predicate).
  template <class Keep, class Visit>
  void forEach(const PixelRange& r, std::uint64_t& degenerateEvents, Keep&& keep, Visit&& visit) const {
    const Edges edges(*this, r);
    for (int j = r.j0; j <= r.j1; ++j) {
      const RowSpans row = spans(edges, j);
      for (int k = 0; k < row.count; ++k) {
        const Span& s = row.span[k];
        if (!s.test) {
          for (int i = s.i0; i <= s.i1; ++i)
            if (keep(i, j)) visit(i, j);
          continue;
        }
        for (int i = s.i0; i <= s.i1; ++i)
          if (keep(i, j) && triangleHitOriented(id_[0], p_[0], id_[1], p_[1], id_[2], p_[2], area_, Camera::pixelCenter(i, j),
                                  degenerateEvents))
            visit(i, j);
      }
    }
  }

  // Pixel runs of one row, disjoint and left to right: `test` runs need the exact test, the
  // others are covered. At most the covered run and one run per edge.
  struct Span {
    int i0, i1;
    bool test;
  };
  struct RowSpans {
    int count = 0;
    Span span[4];
  };
  // The row-independent part of spans() for the pixels of box r. Per edge k (p_[k] -> p_[k+1]):
  // the inverse slope du/dv (du for a horizontal edge), its kind (coverage_detail), whether a
  // pixel inside lies right of its crossing, and the crossing's error bound over r's rows
  // (infinite when it is not small: each row then computes its own).
  struct Edges {
    Edges(const TriangleCoverage& t, const PixelRange& r);
    int i0, i1;
    double uFirst, uLast;    // the centres of pixels i0 and i1
    double uBefore, uAfter;  // i0 - 1 and i1 + 1: a crossing between them may need a test
    double slope[3], bound[3];
    std::uint8_t kind[3];
    bool lower[3];
    // The plain path of spans(), taken when every edge but at most one horizontal one crosses
    // each row at a point its box bound covers. Per edge: the slope and bound it uses (for
    // the horizontal edge 0 and -1, which give a crossing no centre can lie within) and what
    // is added to the crossing's bounds so that one max and one min keep lo and hi (0 on the
    // edge's own side, ∓infinity on the other; both infinite for the horizontal edge). The
    // horizontal edge's row, and whether the inside lies above it.
    bool plain, horizontal, insideAbove;
    double horizontalV;
    double plainSlope[3], plainBound[3], loAdd[3], hiAdd[3];
  };
  // Row j of the box e was set up for (inline, below).
  RowSpans spans(const Edges& e, int j) const;
  // The same by the general path: any edge, the rows along a horizontal edge.
  RowSpans spansGeneral(const Edges& e, int j) const;
  // Both paths' end: the test pixels sorted, each once (two edges may test the same pixel,
  // next to a vertex), then the covered run c0..c1 where it is not empty, in its place.
  static RowSpans testRuns(Span* tests, int testCount);
  static void addCoveredRun(RowSpans& out, int c0, int c1);

 private:
  std::uint32_t id_[3];
  P2 p_[3];
  int area_;
};

inline TriangleCoverage::TriangleCoverage(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, std::uint32_t ic, P2 c,
                                          int area)
    : id_{ia, ib, ic}, p_{a, b, c}, area_(area) {}

inline TriangleCoverage::RowSpans TriangleCoverage::testRuns(Span* tests, int testCount) {
  RowSpans out;
  coverage_detail::sortByStart(tests, testCount);
  for (int k = 0; k < testCount; ++k)
    if (out.count == 0 || tests[k].i0 != out.span[out.count - 1].i0) out.span[out.count++] = tests[k];
  return out;
}

inline void TriangleCoverage::addCoveredRun(RowSpans& out, int c0, int c1) {
  if (c0 > c1) return;
  out.span[out.count++] = {c0, c1, false};
  coverage_detail::sortByStart(out.span, out.count);
}

// Inline: it runs once per row of every projected face. Nearly every row takes the plain path,
// which makes the general path's decisions with selects instead of branches: whether a
// projected face covers a row, and where its edges cross it, is at random to a predictor (on
// SPX the general path's branches were half of ZSweep's mispredicts).
inline TriangleCoverage::RowSpans TriangleCoverage::spans(const Edges& e, int j) const {
  using namespace coverage_detail;
  const double v = double(j) + 0.5;
  if (!e.plain || (e.horizontal && v == e.horizontalV)) return spansGeneral(e, j);
  const int i0 = e.i0, i1 = e.i1;
  // A row on the outer side of the horizontal edge is not covered (its tests still stand).
  const bool outside = e.horizontal && (v > e.horizontalV) != e.insideAbove;
  double lo = -INFINITY, hi = INFINITY;
  Span tests[3];
  int testCount = 0;
  for (int k = 0; k < 3; ++k) {
    const P2 s = p_[k];
    const double dv = v - s.v, q = e.plainSlope[k] * dv, x = s.u + q;
    const double xLo = x - e.plainBound[k], xHi = x + e.plainBound[k];
    lo = std::max(lo, xHi + e.loAdd[k]);
    hi = std::min(hi, xLo + e.hiAdd[k]);
    // The one centre that may lie within the bound (as in spansGeneral), kept when it does.
    const int n = floorInt(std::min(std::max(x, e.uBefore), e.uAfter));
    const double centre = double(n) + 0.5;
    tests[testCount] = {n, n, true};
    testCount += (x > e.uBefore) & (x < e.uAfter) & (n >= i0) & (n <= i1) & (centre >= xLo) & (centre <= xHi);
  }
  // The first centre above lo and the last below hi, compared exactly as in spansGeneral;
  // clamped to the box first (a bound beyond it leaves the run's end at the box's, or the run
  // empty).
  const double loC = std::min(std::max(lo, e.uBefore), e.uAfter), hiC = std::min(std::max(hi, e.uBefore), e.uAfter);
  const int n0 = floorInt(loC), n1 = floorInt(hiC);
  const int c0 = std::max(i0, n0 + int(double(n0) + 0.5 <= loC));
  const int c1 = outside ? i0 - 1 : std::min(i1, n1 - int(double(n1) + 0.5 >= hiC));
  if (testCount == 0) {  // nearly always: the run alone, without a branch on its emptiness
    RowSpans out;
    out.span[0] = {c0, c1, false};
    out.count = int(c0 <= c1);
    return out;
  }
  RowSpans out = testRuns(tests, testCount);
  addCoveredRun(out, c0, c1);
  return out;
}

inline TriangleCoverage::RowSpans TriangleCoverage::spansGeneral(const Edges& e, int j) const {
  using namespace coverage_detail;
  const int i0 = e.i0, i1 = e.i1;
  const double v = double(j) + 0.5;
  // The covered run is lo < u < hi; a pixel centre within an edge's bound of its crossing is
  // tested.
  double lo = -INFINITY, hi = INFINITY;
  bool covered = true;
  Span tests[3];
  int testCount = 0;
  for (int k = 0; k < 3; ++k) {
    const P2 s = p_[k];
    if (e.kind[k] == kHorizontal) {
      // On the edge's own row every determinant is 0: the perturbation decides each pixel.
      if (v == s.v) return {1, {{i0, i1, true}}};
      const int side = (e.slope[k] > 0) == (v > s.v) ? 1 : -1;
      if (side != area_) covered = false;
      continue;
    }
    if (e.kind[k] == kUnsafe) return {1, {{i0, i1, true}}};
    // The crossing, and its bound: the box's, or where that is not small the row's own.
    const double dv = v - s.v, q = e.slope[k] * dv, x = s.u + q;
    double bound = e.bound[k];
    if (!(bound < 0.25)) {
      bound = crossingBound(x, q, dv);
      if (!(bound < 0.25)) return {1, {{i0, i1, true}}};
    }
    const double xLo = x - bound, xHi = x + bound;
    if (e.lower[k]) lo = std::max(lo, xHi);
    else hi = std::min(hi, xLo);
    // Pixel centres are 1 apart and the bound is below 1/4: only the centre floor(x) + 0.5
    // can lie within it.
    if (x > e.uBefore && x < e.uAfter) {
      const int n = floorInt(x);
      const double centre = double(n) + 0.5;
      if (n >= i0 && n <= i1 && centre >= xLo && centre <= xHi) tests[testCount++] = {n, n, true};
    }
  }
  // The covered run lies strictly beyond every bound, so no test pixel is in it; two edges may
  // test the same pixel (next to a vertex): once is enough.
  RowSpans out = testRuns(tests, testCount);
  if (covered) {
    // The first centre above lo and the last below hi, compared exactly.
    int c0 = i0, c1 = i1;
    if (lo >= e.uFirst) {
      if (!(lo < e.uLast)) return out;
      const int n = floorInt(lo);
      c0 = double(n) + 0.5 > lo ? n : n + 1;
    }
    if (hi <= e.uLast) {
      if (!(hi > e.uFirst)) return out;
      const int n = floorInt(hi);
      c1 = double(n) + 0.5 < hi ? n : n - 1;
    }
    addCoveredRun(out, c0, c1);
  }
  return out;
}

}  // namespace umvr
