// The paper's Table 1 row for a mesh: counts of vertices, cells, unique triangular faces and
// boundary faces (faces of exactly one cell), computed from the mesh alone.
#pragma once
#include <cstdint>
#include <string>

#include "mesh.h"

namespace umvr {

struct MeshInfo {
  std::uint64_t vertices = 0, tets = 0, hexes = 0;
  std::uint64_t faces = 0;          // unique triangles (hex quads split as ARCHITECTURE.md §2)
  std::uint64_t boundaryFaces = 0;  // triangles of exactly one cell
  std::uint64_t nonManifoldFaces = 0;  // triangles of more than two cells
  std::uint64_t zeroVolumeCells = 0;
  std::uint64_t meshBytes = 0;
  Bounds bounds;
  double scalarMin = 0, scalarMax = 0;
};

MeshInfo computeMeshInfo(const Mesh& mesh);

}  // namespace umvr
