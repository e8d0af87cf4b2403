// The validation report as JSON (apart from validate.cpp, which carries CGAL's compile cost).
#include "validate.h"

namespace umvr {

nlohmann::json toJson(const ValidationReport& r) {
  return {{"valid", r.valid()},
          {"cells", r.cells},
          {"invertedCells", r.invertedCells},
          {"zeroVolumeCells", r.zeroVolumeCells},
          {"repeatedVertexCells", r.repeatedVertexCells},
          {"foldedFaces", r.foldedFaces},
          {"foldedFaceCells", r.foldedFaceCells},
          {"nonManifoldFaces", r.nonManifoldFaces},
          {"selfIntersectingCells", r.selfIntersectingCells},
          {"overlappingSeamFaces", r.overlappingSeamFaces},
          {"boundaryFaces", r.boundaryFaces},
          {"openBoundaryEdges", r.openBoundaryEdges},
          {"nonManifoldBoundaryEdges", r.nonManifoldBoundaryEdges},
          {"unusedVertices", r.unusedVertices},
          {"duplicatePositions", r.duplicatePositions},
          {"reorientedByLoader", r.reorientedByLoader}};
}

}  // namespace umvr
