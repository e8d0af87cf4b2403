// Mesh validation with exact predicates (CGAL's Exact_predicates_inexact_constructions_kernel
// orientation test, so a sign is never wrong because of rounding):
// - cell orientation: every cell must have positive orientation (loaders orient cells with
//   a floating-point volume; an exact sign that disagrees is reported as inverted), zero-volume
//   cells are counted (real data keeps them: the Blunt Fin has 77) but are not an error;
// - folded faces: the two cells on an interior face must lie on opposite sides of it;
// - non-manifold faces: a triangle of more than two cells;
// - self-intersecting hexes: two of a hex's triangles that share no vertex intersect (a hex
//   twisted by more than 90° keeps every corner tet positive, so orientation misses it);
// - overlapping seams: tet faces at the same three positions with other ids (an unwelded
//   seam) where more than two cells meet or two lie on one side (e.g. a sliver with its own
//   copies of a face's vertices, laid inside the cell across that face);
// - the boundary is closed: every boundary edge is shared by an even number of boundary
//   triangles (exactly two on a 2-manifold boundary; four or more is reported apart).
// umvr info --validate prints the report and exits non-zero when the mesh is invalid.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "../algorithms/common/mesh.h"

namespace umvr {

struct ValidationReport {
  std::uint64_t cells = 0;
  std::uint64_t invertedCells = 0;       // exact orientation negative (hex: any corner tet)
  std::uint64_t zeroVolumeCells = 0;     // exact orientation zero (hex: any corner tet)
  std::uint64_t repeatedVertexCells = 0; // a cell naming one vertex twice
  std::uint64_t foldedFaces = 0;         // interior tet face with both cells on one side
  std::uint64_t nonManifoldFaces = 0;    // triangle of more than two cells
  std::uint64_t selfIntersectingCells = 0;  // hex whose triangles cross (a twisted hex)
  std::uint64_t overlappingSeamFaces = 0;   // coincident faces of other ids that overlap
  std::uint64_t boundaryFaces = 0;
  std::uint64_t openBoundaryEdges = 0;        // odd number of boundary triangles
  std::uint64_t nonManifoldBoundaryEdges = 0; // even, but four or more
  std::uint64_t unusedVertices = 0;
  std::uint64_t duplicatePositions = 0;  // vertices at the position of an earlier one
  std::uint64_t reorientedByLoader = 0;  // cells the loader flipped (mesh.reorientedCells)
  long long firstInvertedCell = -1, firstFoldedFaceCell = -1, firstNonManifoldFaceCell = -1;
  long long firstSelfIntersectingCell = -1, firstOverlappingSeamCell = -1;
  std::vector<std::uint64_t> foldedFaceCells;  // the cells on either side of a folded face, sorted

  bool valid() const {
    return invertedCells == 0 && repeatedVertexCells == 0 && foldedFaces == 0 && nonManifoldFaces == 0 &&
           openBoundaryEdges == 0 && selfIntersectingCells == 0 && overlappingSeamFaces == 0;
  }
  // Human-readable lines, errors first, then warnings and counts.
  std::string text() const;
};

ValidationReport validateMesh(const Mesh& mesh);
nlohmann::json toJson(const ValidationReport& report);

}  // namespace umvr
