// Exact, consistently perturbed 2-D predicates in view space: the robustness every ray
// caster here relies on. A pixel ray is the view-space point p; to decide on which side of
// a projected edge it lies, p is treated as p + ε·(1, η) with 0 < η ≪ ε ≪ 1 (a symbolic
// perturbation, as in Edelsbrunner & Mücke's simulation of simplicity). Evaluated with an
// exact orient2d this means: a perturbed point is never on an edge or vertex, every point of
// a cell's silhouette lies in exactly one front face and one back face, and two cells sharing
// a face agree on whether the ray crosses it. So a ray through a vertex or along an edge, or
// one lying in a face plane, needs no case analysis and can neither be lost nor counted twice.
#pragma once
#include <cstdint>

namespace umvr {

// 2-D point in view space (u right, v down, pixel units).
struct P2 {
  double u, v;
};

// Sign of (b - a) × (c - a) when plain double arithmetic certifies it, else 0 (undecided).
// The bound is Shewchuk's ccwerrboundA, slightly enlarged: a sign returned here is the exact
// sign. Inline so that hot loops can try it before the exact path.
inline int orient2dFilter(P2 a, P2 b, P2 c) {
  const double l = (b.u - a.u) * (c.v - a.v);
  const double r = (b.v - a.v) * (c.u - a.u);
  const double det = l - r;
  constexpr double eps = 1.1102230246251565e-16;  // 2^-53
  constexpr double bound = (3.0 + 16.0 * eps) * eps * 1.01;
  const double mag = (l < 0 ? -l : l) + (r < 0 ? -r : r);
  if (det > bound * mag) return 1;
  if (-det > bound * mag) return -1;
  return 0;
}

// Sign of (b - a) × (c - a) by exact expansion arithmetic (the filter's fallback).
int orient2dExact(P2 a, P2 b, P2 c);

// Two of the points are the same: the exact determinant is 0 (the filter cannot tell).
inline bool twoCoincide(P2 a, P2 b, P2 c) {
  return (a.u == b.u && a.v == b.v) || (b.u == c.u && b.v == c.v) || (a.u == c.u && a.v == c.v);
}

// Sign of the exact determinant (b - a) × (c - a): +1, 0 or -1. The certified filter above,
// then an exact 0 when two of the points coincide (a face whose projection has two coincident
// vertices, e.g. a grid line along the view: common in PLOT3D meshes seen along an axis, and
// the filter cannot decide it because both products are 0), then exact arithmetic. Inline:
// this is the one fast path every algorithm's predicates go through.
inline int orient2dSign(P2 a, P2 b, P2 c) {
  if (const int s = orient2dFilter(a, b, c)) return s;
  return twoCoincide(a, b, c) ? 0 : orient2dExact(a, b, c);
}

// The symbolic perturbation of edgeSide below, for an edge a != b whose exact determinant
// with p is 0.
int perturbedSide(P2 a, P2 b);

// Side of the perturbed point p relative to the directed edge a → b, never 0 unless a == b:
// +1 when p + ε(1,η) is to the left ((b - a) × (p - a) > 0). `degenerate` is set when the
// unperturbed determinant was exactly 0 (the ray passes through the edge's line).
// Inline up to the filter, which decides nearly every call; the rest is one call, so that the
// ray casters' walks do not save their registers around the common case.
int edgeSideUnfiltered(P2 a, P2 b, P2 p, bool& degenerate);
[[gnu::always_inline]] inline int edgeSide(P2 a, P2 b, P2 p, bool& degenerate) {
  if (const int s = orient2dFilter(a, b, p)) return s;
  return edgeSideUnfiltered(a, b, p, degenerate);
}

// Same as edgeSide, but computed on the edge in a canonical direction (from the lower to
// the higher vertex id) and flipped as needed, so that both triangles sharing an edge see
// exactly the same arithmetic.
[[gnu::always_inline]] inline int edgeSideCanonical(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, P2 p,
                                                    bool& degenerate) {
  return ia < ib ? edgeSide(a, b, p, degenerate) : -edgeSide(b, a, p, degenerate);
}

// Does the perturbed point p lie in the projected triangle (ids ia, ib, ic) whose
// orientation `area` = orient2dSign(a, b, c) is known and non-zero? Returns `area` when it
// does, else 0; `degenerateEvents` counts exactly-zero determinants met on the way.
inline int triangleHitOriented(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, std::uint32_t ic, P2 c, int area,
                               P2 p, std::uint64_t& degenerateEvents) {
  bool deg = false;
  int result = 0;
  if (edgeSideCanonical(ia, a, ib, b, p, deg) == area && edgeSideCanonical(ib, b, ic, c, p, deg) == area &&
      edgeSideCanonical(ic, c, ia, a, p, deg) == area)
    result = area;
  if (deg) ++degenerateEvents;
  return result;
}

// Does the perturbed point p lie in the projected triangle (ids ia, ib, ic)? Returns +1 when
// it does and the triangle is counter-clockwise in (u, v) (a back face of its cell, for an
// outward triangle), -1 when it does and the triangle is clockwise (a front face), 0 when it
// does not or the triangle's projection has zero area.
inline int triangleHit(std::uint32_t ia, P2 a, std::uint32_t ib, P2 b, std::uint32_t ic, P2 c, P2 p,
                       std::uint64_t& degenerateEvents) {
  const int area = orient2dSign(a, b, c);
  return area == 0 ? 0 : triangleHitOriented(ia, a, ib, b, ic, c, area, p, degenerateEvents);
}

}  // namespace umvr
