// CGAL is header-only but heavy to compile: it is included here and nowhere else.
#include "validate.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

#include "../algorithms/common/cell_topology.h"

namespace umvr {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;

// Corner tets of a VTK hex: each corner with its three edge neighbours, in the order that is
// positive for an undistorted, positively oriented hex.
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};

struct FaceUse {
  Tri key;
  std::uint32_t cell;
  std::uint32_t opposite;  // tets: the vertex opposite the face; hexes: unused
  bool operator<(const FaceUse& o) const { return std::tie(key, cell) < std::tie(o.key, o.cell); }
};

// Do two of the hex's triangles that share no vertex intersect? (Exact predicates: touching
// counts, which an undistorted or mildly non-planar hex never does.)
bool hexSelfIntersects(const Mesh& mesh, const std::vector<Point>& pts, std::size_t c) {
  Tri tris[12];
  cellTriangles(mesh, c, tris);
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b) {
      const Tri &s = tris[a], &t = tris[b];
      bool shared = false;
      for (std::uint32_t x : s)
        for (std::uint32_t y : t) shared |= x == y || mesh.points[x] == mesh.points[y];
      if (shared) continue;
      if (CGAL::do_intersect(Triangle(pts[s[0]], pts[s[1]], pts[s[2]]), Triangle(pts[t[0]], pts[t[1]], pts[t[2]])))
        return true;
    }
  return false;
}

// A boundary tet face keyed by its positions (sorted), for matching the two sides of a seam.
struct SeamFace {
  std::array<Vec3, 3> at;
  std::uint32_t cell, opposite;
  bool boundary;
  bool operator<(const SeamFace& o) const {
    for (int k = 0; k < 3; ++k) {
      if (std::tie(at[k].x, at[k].y, at[k].z) != std::tie(o.at[k].x, o.at[k].y, o.at[k].z))
        return std::tie(at[k].x, at[k].y, at[k].z) < std::tie(o.at[k].x, o.at[k].y, o.at[k].z);
    }
    return cell < o.cell;
  }
  bool samePlace(const SeamFace& o) const { return at == o.at; }
};

}  // namespace

ValidationReport validateMesh(const Mesh& mesh) {
  ValidationReport r;
  r.cells = mesh.cellCount();
  r.reorientedByLoader = mesh.reorientedCells;
  std::vector<Point> pts;
  pts.reserve(mesh.points.size());
  for (const Vec3& p : mesh.points) pts.emplace_back(p.x, p.y, p.z);
  const bool tet = mesh.cellType == CellType::Tet;

  // Check each cell's exact orientation.
  std::vector<char> used(mesh.points.size(), 0);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const std::uint32_t* v = mesh.cell(c);
    std::array<std::uint32_t, 8> sorted{};
    std::copy(v, v + mesh.stride(), sorted.begin());
    std::sort(sorted.begin(), sorted.begin() + mesh.stride());
    if (std::adjacent_find(sorted.begin(), sorted.begin() + mesh.stride()) != sorted.begin() + mesh.stride())
      ++r.repeatedVertexCells;
    for (int k = 0; k < mesh.stride(); ++k) used[v[k]] = 1;
    bool negative = false, zero = false;
    if (tet) {
      const auto o = CGAL::orientation(pts[v[0]], pts[v[1]], pts[v[2]], pts[v[3]]);
      negative = o == CGAL::NEGATIVE;
      zero = o == CGAL::ZERO;
    } else {
      for (const auto& t : kHexCorners) {
        const auto o = CGAL::orientation(pts[v[t[0]]], pts[v[t[1]]], pts[v[t[2]]], pts[v[t[3]]]);
        negative |= o == CGAL::NEGATIVE;
        zero |= o == CGAL::ZERO;
      }
    }
    if (negative) {
      if (r.firstInvertedCell < 0) r.firstInvertedCell = static_cast<long long>(c);
      ++r.invertedCells;
    } else if (zero) {
      ++r.zeroVolumeCells;
    } else if (!tet && hexSelfIntersects(mesh, pts, c)) {
      if (r.firstSelfIntersectingCell < 0) r.firstSelfIntersectingCell = static_cast<long long>(c);
      ++r.selfIntersectingCells;
    }
  }
  r.unusedVertices = std::size_t(std::count(used.begin(), used.end(), 0));

  // Group the cells' triangles by vertex set: one use is a boundary face, two an interior
  // face, more a non-manifold face.
  std::vector<FaceUse> uses;
  uses.reserve(mesh.cellCount() * std::size_t(trianglesPerCell(mesh.cellType)));
  Tri tris[12];
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const int n = cellTriangles(mesh, c, tris);
    for (int t = 0; t < n; ++t)
      uses.push_back({sortedTri(tris[t]), std::uint32_t(c), tet ? mesh.cell(c)[t] : 0u});
  }
  std::sort(uses.begin(), uses.end());
  std::vector<std::uint64_t> boundaryEdges;
  std::vector<SeamFace> seamFaces;
  auto edgeKey = [](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
  };
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const Tri& k = uses[i].key;
    // A zero-volume cell's faces may lie on anything (collapsed grid points): only cells
    // with volume on the face's side take part in the seam check.
    if (tet)
      for (std::size_t u = i; u < j; ++u) {
        if (CGAL::orientation(pts[k[0]], pts[k[1]], pts[k[2]], pts[uses[u].opposite]) == CGAL::ZERO) continue;
        SeamFace f{{mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]]}, uses[u].cell, uses[u].opposite, j - i == 1};
        std::sort(f.at.begin(), f.at.end(), [](const Vec3& p, const Vec3& q) {
          return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
        });
        seamFaces.push_back(f);
      }
    if (j - i == 1) {
      ++r.boundaryFaces;
      boundaryEdges.push_back(edgeKey(k[0], k[1]));
      boundaryEdges.push_back(edgeKey(k[1], k[2]));
      boundaryEdges.push_back(edgeKey(k[0], k[2]));
    } else if (j - i > 2) {
      if (r.firstNonManifoldFaceCell < 0) r.firstNonManifoldFaceCell = uses[i].cell;
      ++r.nonManifoldFaces;
    } else if (tet) {
      // The two opposite vertices must lie strictly on opposite sides of the face (a zero
      // side belongs to a zero-volume cell, counted above).
      const auto s0 = CGAL::orientation(pts[k[0]], pts[k[1]], pts[k[2]], pts[uses[i].opposite]);
      const auto s1 = CGAL::orientation(pts[k[0]], pts[k[1]], pts[k[2]], pts[uses[i + 1].opposite]);
      if (s0 != CGAL::ZERO && s0 == s1) {
        if (r.firstFoldedFaceCell < 0) r.firstFoldedFaceCell = uses[i].cell;
        ++r.foldedFaces;
        r.foldedFaceCells.push_back(uses[i].cell);
        r.foldedFaceCells.push_back(uses[i + 1].cell);
      }
    }
    i = j;
  }
  // Faces at the same three positions but not the same ids (an unwelded seam): at most two
  // cells may meet there, on opposite sides; a third, or a second on the same side, overlaps.
  std::sort(seamFaces.begin(), seamFaces.end());
  for (std::size_t i = 0; i < seamFaces.size();) {
    std::size_t j = i + 1;
    while (j < seamFaces.size() && seamFaces[j].samePlace(seamFaces[i])) ++j;
    bool seam = false;
    for (std::size_t u = i; u < j; ++u) seam |= seamFaces[u].boundary;
    const SeamFace& f = seamFaces[i];
    bool overlap = seam && j - i > 2;
    if (seam && j - i == 2) {
      const Point a(f.at[0].x, f.at[0].y, f.at[0].z), b(f.at[1].x, f.at[1].y, f.at[1].z),
          c(f.at[2].x, f.at[2].y, f.at[2].z);
      const auto s0 = CGAL::orientation(a, b, c, pts[f.opposite]);
      overlap = s0 != CGAL::ZERO && s0 == CGAL::orientation(a, b, c, pts[seamFaces[i + 1].opposite]);
    }
    if (overlap) {
      if (r.firstOverlappingSeamCell < 0) r.firstOverlappingSeamCell = f.cell;
      ++r.overlappingSeamFaces;
    }
    i = j;
  }
  std::sort(r.foldedFaceCells.begin(), r.foldedFaceCells.end());
  r.foldedFaceCells.erase(std::unique(r.foldedFaceCells.begin(), r.foldedFaceCells.end()), r.foldedFaceCells.end());
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  for (std::size_t i = 0; i < boundaryEdges.size();) {
    std::size_t j = i + 1;
    while (j < boundaryEdges.size() && boundaryEdges[j] == boundaryEdges[i]) ++j;
    if ((j - i) % 2 == 1) ++r.openBoundaryEdges;
    else if (j - i > 2) ++r.nonManifoldBoundaryEdges;
    i = j;
  }

  // Coincident vertices (collapsed grid points, periodic seams).
  std::vector<std::uint32_t> order(mesh.points.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = mesh.points[a], &q = mesh.points[b];
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < order.size(); ++i)
    if (mesh.points[order[i]] == mesh.points[order[i - 1]]) ++r.duplicatePositions;
  return r;
}

std::string ValidationReport::text() const {
  std::ostringstream o;
  auto line = [&](const char* what, std::uint64_t n, const char* note) {
    o << "  " << what << ": " << n;
    if (n && *note) o << "  (" << note << ")";
    o << "\n";
  };
  o << (valid() ? "valid" : "INVALID") << " (" << cells << " cells, exact predicates)\n";
  o << "errors:\n";
  line("inverted cells", invertedCells, "exact orientation negative");
  if (firstInvertedCell >= 0) o << "    first inverted cell: " << firstInvertedCell << "\n";
  line("cells with a repeated vertex", repeatedVertexCells, "");
  line("folded faces", foldedFaces, "both cells on one side of their shared face");
  if (firstFoldedFaceCell >= 0) o << "    first folded face in cell: " << firstFoldedFaceCell << "\n";
  line("non-manifold faces", nonManifoldFaces, "a triangle of three or more cells");
  if (firstNonManifoldFaceCell >= 0) o << "    first non-manifold face in cell: " << firstNonManifoldFaceCell << "\n";
  line("open boundary edges", openBoundaryEdges, "boundary is not closed");
  line("self-intersecting cells", selfIntersectingCells, "two triangles of a hex cross: a twisted hex");
  if (firstSelfIntersectingCell >= 0) o << "    first self-intersecting cell: " << firstSelfIntersectingCell << "\n";
  line("overlapping seam faces", overlappingSeamFaces, "faces at one place, other ids: the cells overlap");
  if (firstOverlappingSeamCell >= 0) o << "    first overlapping seam face in cell: " << firstOverlappingSeamCell << "\n";
  o << "warnings:\n";
  line("zero-volume cells", zeroVolumeCells, "kept, as the design requires");
  line("non-manifold boundary edges", nonManifoldBoundaryEdges, "four or more boundary triangles meet");
  line("unused vertices", unusedVertices, "");
  line("duplicate vertex positions", duplicatePositions, "collapsed points or a seam");
  line("cells reoriented by the loader", reorientedByLoader, "");
  o << "boundary faces: " << boundaryFaces << "\n";
  return o.str();
}

}  // namespace umvr
