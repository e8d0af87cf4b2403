#include "face_table.h"

#include <algorithm>
#include <tuple>

#include "../common/cell_topology.h"
#include "../common/orientation.h"

namespace umvr::zsweep {
namespace {

// One cell's triangle before merging: its sorted vertex ids, whether the cell's outward
// order is an odd permutation of them (bit 0), and whether the cell has non-zero volume
// (bit 1).
struct CellTriangle {
  std::uint32_t v[3];
  std::uint32_t flipped;
  bool operator<(const CellTriangle& o) const {
    return std::tie(v[0], v[1], v[2]) < std::tie(o.v[0], o.v[1], o.v[2]);
  }
  bool sameFace(const CellTriangle& o) const { return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2]; }
};

// Is (t0, t1, t2) a cyclic rotation of the sorted (s0, s1, s2)?
bool evenPermutation(const Tri& t, const Tri& s) {
  if (t[0] == s[0]) return t[1] == s[1];
  if (t[0] == s[1]) return t[1] == s[2];
  return t[1] == s[0];
}

}  // namespace

FaceTable::FaceTable(CountingResource& memory)
    : faces_(memory.named("faces")), useOffsets_(memory.named("faceUseSets")), useFaces_(memory.named("faceUseSets")) {}

void FaceTable::build(const Mesh& mesh, CountingResource& memory) {
  faces_.clear();
  faces_.shrink_to_fit();
  useOffsets_.clear();
  useOffsets_.shrink_to_fit();
  useFaces_.clear();
  useFaces_.shrink_to_fit();
  boundaryFaces_ = 0;

  std::uint64_t mergedFaces = 0;
  {
    // Gather every cell's triangles and sort them so that a shared face's two copies meet.
    std::pmr::vector<CellTriangle> all(memory.named("faceBuildScratch"));
    all.reserve(mesh.cellCount() * std::size_t(trianglesPerCell(mesh.cellType)));
    Tri tris[12];
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
      const int n = cellTriangles(mesh, c, tris);
      const std::uint32_t solid = mesh.zeroVolumeCells == 0 || cellVolumeSign(mesh, c) != 0 ? 2u : 0u;
      for (int t = 0; t < n; ++t) {
        const Tri s = sortedTri(tris[t]);
        all.push_back({{s[0], s[1], s[2]}, (evenPermutation(tris[t], s) ? 0u : 1u) | solid});
      }
    }
    scratchPeakBytes_ = capacityBytes(all);
    std::sort(all.begin(), all.end());
    for (std::size_t k = 0; k < all.size();) {
      std::size_t e = k + 1;
      while (e < all.size() && all[e].sameFace(all[k])) ++e;
      ++mergedFaces;
      k = e;
    }
    // Keep one record per face: a face of exactly one cell is on the boundary and remembers
    // that cell's outward orientation (a face listed by three or more cells, which a valid
    // mesh never has, is treated as interior).
    faces_.reserve(mergedFaces);
    for (std::size_t k = 0; k < all.size();) {
      std::size_t e = k + 1;
      while (e < all.size() && all[e].sameFace(all[k])) ++e;
      SweepFace f{{all[k].v[0], all[k].v[1], all[k].v[2]}, 0};
      if (e - k == 1) {
        f.flags = kFaceBoundary | ((all[k].flipped & 1u) ? kFaceFlipped : 0u);
        ++boundaryFaces_;
      }
      for (std::size_t u = k; u < e; ++u)
        if (all[u].flipped & 2u) f.flags |= (all[u].flipped & 1u) ? kFaceSolidOdd : kFaceSolidEven;
      faces_.push_back(f);
      k = e;
    }
  }

  // Use sets: the faces of each vertex, as offsets into one flat array.
  const std::size_t vertices = mesh.points.size();
  useOffsets_.assign(vertices + 1, 0);
  for (const SweepFace& f : faces_)
    for (std::uint32_t v : f.v) ++useOffsets_[v + 1];
  for (std::size_t v = 0; v < vertices; ++v) useOffsets_[v + 1] += useOffsets_[v];
  useFaces_.resize(useOffsets_[vertices]);
  // Fill from the back so the offsets end where they started, without a second counter array.
  for (std::size_t f = faces_.size(); f-- > 0;)
    for (std::uint32_t v : faces_[f].v) useFaces_[--useOffsets_[v + 1]] = std::uint32_t(f);
  // After the backwards fill useOffsets_[v + 1] holds v's start: shift the array down by one.
  for (std::size_t v = 0; v < vertices; ++v) useOffsets_[v] = useOffsets_[v + 1];
  useOffsets_[vertices] = std::uint32_t(useFaces_.size());
}

}  // namespace umvr::zsweep
