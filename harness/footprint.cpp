#include "footprint.h"

#include <algorithm>

namespace umvr {
namespace {

struct Point2 {
  double u, v;
};

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// Counter-clockwise convex hull (Andrew's monotone chain); collinear points dropped.
std::vector<Point2> convexHull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  if (p.size() < 3) return p;
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

bool inside(const std::vector<Point2>& hull, const Point2& q) {
  if (hull.size() < 3) return false;  // a cell projecting to a segment or a point covers no pixel centre
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross2(hull[i], hull[(i + 1) % hull.size()], q) < 0) return false;
  return true;
}

}  // namespace

std::vector<std::uint8_t> cellFootprint(const Mesh& mesh, const View& view, const std::vector<std::uint64_t>& cells) {
  std::vector<std::uint8_t> mask(std::size_t(view.imageWidth) * std::size_t(view.imageHeight), 0);
  const Camera camera(view);
  for (const std::uint64_t c : cells) {
    std::vector<Point2> projected;
    for (int k = 0; k < mesh.stride(); ++k) {
      const Vec3 p = camera.project(mesh.points[mesh.cell(c)[k]]);
      projected.push_back({p.x, p.y});
    }
    const std::vector<Point2> hull = convexHull(projected);
    double uLo = hull.empty() ? 0 : hull[0].u, uHi = uLo, vLo = hull.empty() ? 0 : hull[0].v, vHi = vLo;
    for (const Point2& p : hull) {
      uLo = std::min(uLo, p.u), uHi = std::max(uHi, p.u);
      vLo = std::min(vLo, p.v), vHi = std::max(vHi, p.v);
    }
    PixelRange r;
    if (!pixelRange(uLo, uHi, vLo, vHi, view.imageWidth, view.imageHeight, r)) continue;
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i)
        if (inside(hull, {i + 0.5, j + 0.5})) mask[std::size_t(j) * std::size_t(view.imageWidth) + std::size_t(i)] = 1;
  }
  return mask;
}

}  // namespace umvr
