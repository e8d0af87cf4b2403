// Face parameters of the ray casters (Bunyk's face list, ME-Ray's face store, VF-Ray's
// computedFaces): depth and scalar of a triangle as planes over view space, so that a ray
// (u, v) crossing it reads z = zu·u + zv·v + z0 and s = su·u + sv·v + s0. Computed the same
// way by everyone so that a face shared by two cells gives both the same values.
#pragma once
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "predicates.h"
#include "view.h"

namespace umvr {

template <class Real>
struct FaceParams {
  Real zu, zv, z0;
  Real su, sv, s0;
  Real depthAt(P2 p) const { return zu * Real(p.u) + zv * Real(p.v) + z0; }
  Real scalarAt(P2 p) const { return su * Real(p.u) + sv * Real(p.v) + s0; }
};

// Planes through view-space points a, b, c with scalars sa, sb, sc. The vertices are taken in
// ascending id order by the caller's sortedTri so the arithmetic does not depend on which cell
// asks. A triangle with zero projected area gets flat planes through its centroid (it is
// never hit by the perturbed predicate, so the values only need to be finite).
template <class Real>
FaceParams<Real> makeFaceParams(const ViewPoint<Real>& a, const ViewPoint<Real>& b, const ViewPoint<Real>& c,
                                Real sa, Real sb, Real sc) {
  const Real e1u = b.u - a.u, e1v = b.v - a.v, e2u = c.u - a.u, e2v = c.v - a.v;
  const Real det = e1u * e2v - e1v * e2u;
  if (det == Real(0)) {
    const Real z = (a.z + b.z + c.z) / Real(3), s = (sa + sb + sc) / Real(3);
    return {0, 0, z, 0, 0, s};
  }
  const Real inv = Real(1) / det;
  auto plane = [&](Real fa, Real fb, Real fc, Real& du, Real& dv, Real& f0) {
    const Real d1 = fb - fa, d2 = fc - fa;
    du = (d1 * e2v - d2 * e1v) * inv;
    dv = (d2 * e1u - d1 * e2u) * inv;
    f0 = fa - du * a.u - dv * a.v;
  };
  FaceParams<Real> f;
  plane(a.z, b.z, c.z, f.zu, f.zv, f.z0);
  plane(sa, sb, sc, f.su, f.sv, f.s0);
  return f;
}

// Project every vertex into view space (per frame, into a caller-owned array). In single
// precision the depths are checked first (checkFloatDepths).
template <class Real, class Vec>
void projectVertices(const Camera& camera, const Mesh& mesh, Vec& out) {
  out.resize(mesh.points.size());
  double zLo = INFINITY, zHi = -INFINITY;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const Vec3 q = camera.project(mesh.points[v]);
    out[v] = {Real(q.x), Real(q.y), Real(q.z)};
    if constexpr (!std::is_same_v<Real, double>) zLo = std::min(zLo, q.z), zHi = std::max(zHi, q.z);
  }
  if constexpr (!std::is_same_v<Real, double>) checkFloatDepths(zLo, zHi);
}

}  // namespace umvr
