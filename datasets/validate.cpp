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
  auto edgeKey = [](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
  };
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const Tri& k = uses[i].key;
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
