#include "coverage.h"

#include <cmath>

namespace umvr {

using namespace coverage_detail;

TriangleCoverage::TriangleCoverage(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, std::uint32_t ic, P2 c, int area)
    : id_{ia, ib, ic}, p_{a, b, c}, area_(area) {
  for (int k = 0; k < 3; ++k) {
    const P2 s = p_[k], e = p_[(k + 1) % 3];
    const double du = e.u - s.u, dv = e.v - s.v;
    if (dv == 0) {
      // (b - a) × (p - a) = du · (p.v - a.v): its sign is du's on one side of the edge's row.
      kind_[k] = kHorizontal;
      slope_[k] = du;
      lower_[k] = false;
      continue;
    }
    // (b - a) × (p - a) = -dv · (p.u - x) with x the crossing: inside (its sign is area's)
    // lies right of x when area and dv have opposite signs.
    slope_[k] = du / dv;
    kind_[k] = std::isfinite(slope_[k]) ? kCrossing : kUnsafe;
    lower_[k] = (area > 0) != (dv > 0);
  }
}

}  // namespace umvr
