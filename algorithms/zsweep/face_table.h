// ZSweep's persistent structures (Farias, Mitchell, Silva 2000, §2): the mesh's triangular
// faces, each stored once with a boundary flag, and the "use set" of faces of every vertex,
// through which the sweep finds the faces to project when it reaches a vertex.
#pragma once
#include <cstdint>
#include <memory_resource>
#include <vector>

#include "../common/memory.h"
#include "../common/mesh.h"

namespace umvr::zsweep {

// One triangle of the mesh. `v` is ascending (sortedTri order), so the face parameters are
// computed the same way whichever cell it came from.
struct SweepFace {
  std::uint32_t v[3];
  std::uint32_t flags;
};
// The face belongs to one cell only.
inline constexpr std::uint32_t kFaceBoundary = 1u;
// The cell's outward orientation of a boundary face is an odd permutation of `v`: a hit's
// sign from triangleHit on `v` must be flipped to tell front (entry) from back (exit).
inline constexpr std::uint32_t kFaceFlipped = 2u;
// A cell of non-zero volume (exact sign, cellVolumeSign) has this face in the order of `v`
// (Even) or in the opposite order (Odd). A ray crossing `v` seen counter-clockwise leaves
// the Even side's cell and enters the Odd side's; seen clockwise, the other way round.
inline constexpr std::uint32_t kFaceSolidEven = 4u, kFaceSolidOdd = 8u;

class FaceTable {
 public:
  // Containers live on memory.named("faces") and memory.named("faceUseSets").
  explicit FaceTable(CountingResource& memory);

  // Collect every cell's outward triangles (tets: 4, hexes: 12), merge those shared by two
  // cells, and build the per-vertex use sets. The merge sorts a scratch array that lives on
  // memory.named("faceBuildScratch") and is freed before build returns.
  void build(const Mesh& mesh, CountingResource& memory);

  const std::pmr::vector<SweepFace>& faces() const { return faces_; }
  const std::uint32_t* useBegin(std::uint32_t v) const { return useFaces_.data() + useOffsets_[v]; }
  const std::uint32_t* useEnd(std::uint32_t v) const { return useFaces_.data() + useOffsets_[v + 1]; }
  std::size_t boundaryFaces() const { return boundaryFaces_; }

  std::uint64_t faceBytes() const { return capacityBytes(faces_); }
  std::uint64_t useSetBytes() const { return capacityBytes(useOffsets_) + capacityBytes(useFaces_); }
  std::uint64_t scratchPeakBytes() const { return scratchPeakBytes_; }

 private:
  std::pmr::vector<SweepFace> faces_;
  std::pmr::vector<std::uint32_t> useOffsets_;  // vertex count + 1
  std::pmr::vector<std::uint32_t> useFaces_;    // 3 per face
  std::size_t boundaryFaces_ = 0;
  std::uint64_t scratchPeakBytes_ = 0;
};

}  // namespace umvr::zsweep
