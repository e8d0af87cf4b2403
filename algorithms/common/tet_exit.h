// The exit of a ray from a tetrahedron, shared by the exact-predicate ray casters (VF-Ray,
// ME-Ray, EME-Ray): which back face holds the ray's perturbed pixel centre, decided from the
// entry face the walk came through, with two or three orientation tests instead of the up to
// twelve of testing each back face with triangleHit (and its area test, whose exact fallback
// is taken whenever two vertices project to one point, as on a grid seen along its lines).
#pragma once
#include <cstdint>

#include "predicates.h"

namespace umvr {

// An exit face (b, a, d) of the tet: `face` is its local index in kTetFaces numbering (the
// local index of the vertex it omits), and the cell across enters through (a, b, d). face < 0:
// no back face holds p (the entry face is not the cell's, or the cell is folded).
struct TetExit {
  int face = -1;
  std::uint32_t a = 0, b = 0, d = 0;
  bool degenerate = false;  // an exactly-zero determinant was met (a degenerate event)
};

// The tet with vertex ids v[0..3] entered through its outward triangle (x, y, z), clockwise in
// view space with p inside it; point(id) gives a vertex's projection.
//
// With apex d, the other outward faces are (y, x, d), (z, y, d) and (x, z, d). p is already on
// the inner side of the three entry edges, so which back face holds it is decided by the side
// of p relative to d → x, d → y and d → z alone: (y, x, d) iff tx < 0 < ty, (z, y, d) iff
// ty < 0 < tz, (x, z, d) iff tz < 0 < tx. With the canonical (id-ordered) perturbed edge
// test this is exactly triangleHit(...) == +1 on that face (tet_exit_test.cpp checks it).
template <class Point>
[[gnu::always_inline]] inline TetExit tetExit(const std::uint32_t* v, std::uint32_t x, std::uint32_t y,
                                              std::uint32_t z, const Point& point, P2 p) {
  auto local = [v](std::uint32_t w) { return v[0] == w ? 0 : v[1] == w ? 1 : v[2] == w ? 2 : v[3] == w ? 3 : -8; };
  const int lx = local(x), ly = local(y), lz = local(z), ld = 6 - lx - ly - lz;
  TetExit e;
  if ((lx | ly | lz) < 0) return e;
  e.d = v[ld];
  const P2 pd = point(e.d);
  const int tx = edgeSideCanonical(e.d, pd, x, point(x), p, e.degenerate);
  int ty = 2, tz = 2;
  auto sideY = [&] { return ty == 2 ? (ty = edgeSideCanonical(e.d, pd, y, point(y), p, e.degenerate)) : ty; };
  auto sideZ = [&] { return tz == 2 ? (tz = edgeSideCanonical(e.d, pd, z, point(z), p, e.degenerate)) : tz; };
  if (tx < 0 && sideY() > 0) e.face = lz, e.a = x, e.b = y;
  else if (tx > 0 && sideZ() < 0) e.face = ly, e.a = z, e.b = x;
  else if (sideY() < 0 && sideZ() > 0) e.face = lx, e.a = y, e.b = z;
  return e;
}

}  // namespace umvr
