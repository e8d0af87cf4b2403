// Bunyk's view-independent structures (built once in prepare, persistent): the face list,
// each cell's face indices and the referredBy list of each vertex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <vector>

#include "../common/memory.h"
#include "../common/mesh.h"
#include "../common/use_set.h"

namespace umvr {

inline constexpr std::uint32_t kNoCell = 0xffffffffu;
inline constexpr std::uint32_t kNoFace = 0xffffffffu;

// One triangular face of the mesh, stored once however many cells share it. The vertex ids
// ascend (so FaceParams are computed from the same vertex order whichever cell asks);
// cell[0] is the cell for which that order is outward, cell[1] the cell for which it is
// inward; a boundary face has kNoCell in one slot.
struct BunykFace {
  std::uint32_t v[3];
  std::uint32_t cell[2];
  bool boundary() const { return cell[0] == kNoCell || cell[1] == kNoCell; }
  std::uint32_t other(std::uint32_t c) const { return cell[0] == c ? cell[1] : cell[0]; }
};

struct BunykTopology {
  explicit BunykTopology(CountingResource& memory)
      : faces(memory.named("faces")),
        cellFaces(memory.named("cellFaces")),
        referredByOffsets(memory.named("referredByOffsets")),
        referredByFaces(memory.named("referredByFaces")),
        scratch_(memory.named("faceBuildScratch")) {}

  // Build everything from the mesh. Faces are deduplicated through referredBy, as in the
  // paper: a cell's triangle is looked up among the faces already referring to its lowest
  // vertex. A first pass counts them (faceBuildScratch, freed before build returns).
  void build(const Mesh& mesh);
  std::uint64_t bytes() const;  // the four persistent structures

  std::pmr::vector<BunykFace> faces;
  std::pmr::vector<std::uint32_t> cellFaces;          // trianglesPerCell per cell, cellTriangles order
  std::pmr::vector<std::uint32_t> referredByOffsets;  // vertexCount + 1
  std::pmr::vector<std::uint32_t> referredByFaces;    // faces using each vertex
  std::size_t boundaryFaces = 0;
  std::size_t nonManifoldTriangles = 0;  // a third cell on a face (not representable; ignored)
  // The counting pass's temporary Use_Set, and what was held with it (the offsets).
  std::uint64_t scratchPeakBytes = 0, countPeakBytes = 0;

 private:
  static bool isNewFace(const Mesh& mesh, const UseSet& cellsAt, std::uint32_t c, const Tri* tris, int t);
  std::pmr::memory_resource* scratch_;
};

}  // namespace umvr
