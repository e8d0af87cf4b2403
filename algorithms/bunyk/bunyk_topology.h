// Bunyk's persistent structures (built once in prepare): the face list, each face's record
// (its cells, and room for the planes each frame writes), each cell's face indices and the
// referredBy list of each vertex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <vector>

#include "../common/face_params.h"
#include "../common/memory.h"
#include "../common/mesh.h"
#include "../common/use_set.h"

namespace umvr {

inline constexpr std::uint32_t kNoCell = 0xffffffffu;
inline constexpr std::uint32_t kNoFace = 0xffffffffu;

// One triangular face of the mesh, stored once however many cells share it. The vertex ids
// ascend (so FaceParams are computed from the same vertex order whichever cell asks).
struct BunykFace {
  std::uint32_t v[3];
};

// The two cells of a face: cell[0] is the cell for which the ascending vertex order is
// outward, cell[1] the cell for which it is inward; a boundary face has kNoCell in one slot.
struct BunykFaceCells {
  std::uint32_t cell[2];
  bool boundary() const { return cell[0] == kNoCell || cell[1] == kNoCell; }
  std::uint32_t other(std::uint32_t c) const { return cell[0] == c ? cell[1] : cell[0]; }
};

// What a step reads of the face it leaves by: the depth and scalar planes (refilled every
// frame) and the cell across (set in prepare), in one record, as the paper keeps them with
// the face. Together they are one load: a float record is 32 B, aligned so that it never
// straddles a cache line (the planes alone, 24 B, straddled one in four). A double record is
// 56 B, not padded to 64.
template <class Real>
struct alignas(sizeof(Real) == 4 ? 32 : alignof(Real)) BunykFaceRecord {
  FaceParams<Real> plane;
  BunykFaceCells cells;
};

template <class Real>
struct BunykTopology {
  explicit BunykTopology(CountingResource& memory)
      : faces(memory.named("faces")),
        records(memory.named("faceRecords")),
        cellFaces(memory.named("cellFaces")),
        referredByOffsets(memory.named("referredByOffsets")),
        referredByFaces(memory.named("referredByFaces")),
        scratch_(memory.named("faceBuildScratch")) {}

  // Build everything from the mesh. Faces are deduplicated through referredBy, as in the
  // paper: a cell's triangle is looked up among the faces already referring to its lowest
  // vertex. A first pass counts them (faceBuildScratch, freed before build returns). The
  // records get their cells here and their planes from each frame.
  void build(const Mesh& mesh);
  std::uint64_t bytes() const;  // the five persistent structures

  std::pmr::vector<BunykFace> faces;                    // vertex ids
  std::pmr::vector<BunykFaceRecord<Real>> records;      // per face: planes (per frame) + cells
  std::pmr::vector<std::uint32_t> cellFaces;            // trianglesPerCell per cell, cellTriangles order
  std::pmr::vector<std::uint32_t> referredByOffsets;    // vertexCount + 1
  std::pmr::vector<std::uint32_t> referredByFaces;      // faces using each vertex
  std::size_t boundaryFaces = 0;
  std::size_t nonManifoldTriangles = 0;  // a third cell on a face (not representable; ignored)
  // The counting pass's temporary Use_Set, and what was held with it (the offsets).
  std::uint64_t scratchPeakBytes = 0, countPeakBytes = 0;

 private:
  std::pmr::memory_resource* scratch_;
};

}  // namespace umvr
