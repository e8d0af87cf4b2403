#include "coverage.h"

#include <algorithm>
#include <cmath>

namespace umvr {

using namespace coverage_detail;

TriangleCoverage::Edges::Edges(const TriangleCoverage& t, const PixelRange& r)
    : i0(r.i0),
      i1(r.i1),
      uFirst(double(r.i0) + 0.5),
      uLast(double(r.i1) + 0.5),
      uBefore(double(r.i0) - 1),
      uAfter(double(r.i1) + 1) {
  const double vFirst = double(r.j0) + 0.5, vLast = double(r.j1) + 0.5;
  horizontal = false, insideAbove = false, horizontalV = 0;
  for (int k = 0; k < 3; ++k) {
    const P2 s = t.p_[k], e = t.p_[(k + 1) % 3];
    const double du = e.u - s.u, dv = e.v - s.v;
    bound[k] = INFINITY;
    if (dv == 0) {
      // (b - a) × (p - a) = du · (p.v - a.v): its sign is du's on one side of the edge's row.
      kind[k] = kHorizontal;
      slope[k] = du;
      lower[k] = false;
      // At most one edge of a triangle of non-zero area is horizontal.
      horizontal = true, horizontalV = s.v, insideAbove = (du > 0) == (t.area_ > 0);
      plainSlope[k] = 0, plainBound[k] = -1, loAdd[k] = -INFINITY, hiAdd[k] = INFINITY;
      continue;
    }
    // (b - a) × (p - a) = -dv · (p.u - x) with x the crossing: inside (its sign is area's)
    // lies right of x when area and dv have opposite signs.
    slope[k] = du / dv;
    kind[k] = std::isfinite(slope[k]) ? kCrossing : kUnsafe;
    lower[k] = (t.area_ > 0) != (dv > 0);
    if (kind[k] != kCrossing) continue;
    // Every row's v - s.v, q and x, rounded as spans() rounds them, are at most these in
    // magnitude (rounding is monotone), and so is its bound.
    const double dvMax = std::max(std::abs(vFirst - s.v), std::abs(vLast - s.v));
    const double qMax = std::abs(slope[k]) * dvMax;
    bound[k] = crossingBound(std::abs(s.u) + qMax, qMax, dvMax);
    // A lower edge moves lo, an upper one hi; adding -infinity or +infinity to the other bound
    // (finite on the plain path) leaves that one where it is.
    plainSlope[k] = slope[k], plainBound[k] = bound[k];
    loAdd[k] = lower[k] ? 0 : -INFINITY, hiAdd[k] = lower[k] ? INFINITY : 0;
  }
  plain = true;
  for (int k = 0; k < 3; ++k) plain = plain && (kind[k] == kHorizontal || (kind[k] == kCrossing && bound[k] < 0.25));
}

}  // namespace umvr
