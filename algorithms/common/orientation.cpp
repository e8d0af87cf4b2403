#include "orientation.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "cell_topology.h"

namespace umvr {
namespace {

using Inexact = CGAL::Exact_predicates_inexact_constructions_kernel;
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

int toInt(CGAL::Sign s) { return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0); }

}  // namespace

int orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  using P = Inexact::Point_3;
  return toInt(CGAL::orientation(P(a.x, a.y, a.z), P(b.x, b.y, b.z), P(c.x, c.y, c.z), P(d.x, d.y, d.z)));
}

int cellVolumeSign(const Mesh& mesh, std::size_t c) {
  const std::uint32_t* v = mesh.cell(c);
  const auto& P = mesh.points;
  if (mesh.cellType == CellType::Tet) return orient3dSign(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
  // The sign of a sum of determinants is no orientation predicate: sum the volumes in the
  // exact number type (lazily: intervals first, exact only when they cannot decide).
  auto at = [&](int k) { return Exact::Point_3(P[v[k]].x, P[v[k]].y, P[v[k]].z); };
  Exact::FT volume6 = 0;
  for (const auto& t : kHexSixTets) {
    const Exact::Vector_3 e1 = at(t[1]) - at(t[0]), e2 = at(t[2]) - at(t[0]), e3 = at(t[3]) - at(t[0]);
    volume6 += CGAL::determinant(e1, e2, e3);
  }
  return toInt(CGAL::sign(volume6));
}

}  // namespace umvr
