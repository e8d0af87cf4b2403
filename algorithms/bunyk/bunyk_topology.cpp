#include "bunyk_topology.h"

#include <algorithm>

#include "../common/cell_topology.h"
#include "../common/use_set.h"

namespace umvr {
namespace {

// Is the sorted triangle s the outward triangle t up to a rotation (same orientation)?
bool sameOrientation(const Tri& t, const Tri& s) {
  for (int r = 0; r < 3; ++r)
    if (t[r] == s[0] && t[(r + 1) % 3] == s[1]) return true;
  return false;
}

// Is cell c's triangle t a face no earlier triangle holds (an earlier cell's, or an earlier
// one of c itself: a degenerate cell may repeat one)? Decides both the count and the fill, so
// the two passes agree by construction.
bool isNewFace(const Mesh& mesh, const UseSet& cellsAt, std::uint32_t c, const Tri* tris, int t) {
  const Tri s = sortedTri(tris[t]);
  for (int u = 0; u < t; ++u)
    if (sortedTri(tris[u]) == s) return false;
  for (const std::uint32_t* k = cellsAt.begin(s[0]); k != cellsAt.end(s[0]); ++k)
    if (*k < c && cellHasTriangle(mesh, *k, s)) return false;
  return true;
}

}  // namespace

template <class Real>
void BunykTopology<Real>::build(const Mesh& mesh) {
  const std::size_t cells = mesh.cellCount(), vertices = mesh.points.size();
  const int perCell = trianglesPerCell(mesh.cellType);
  Tri tris[12];

  // Count the faces and each vertex's referredBy length first, through a temporary Use_Set
  // (the cells at each vertex), so that every persistent structure is allocated once at its
  // exact size: the peak is what the frame holds, not an upper-bound layout.
  std::size_t faceCount = 0;
  referredByOffsets.assign(vertices + 1, 0);
  {
    const UseSet cellsAt(mesh, scratch_, scratch_);
    scratchPeakBytes = cellsAt.bytes();
    countPeakBytes = scratchPeakBytes + capacityBytes(referredByOffsets);
    for (std::uint32_t c = 0; c < cells; ++c) {
      const int n = cellTriangles(mesh, c, tris);
      for (int t = 0; t < n; ++t)
        if (isNewFace(mesh, cellsAt, c, tris, t)) {
          ++faceCount;
          for (std::uint32_t v : tris[t]) ++referredByOffsets[v + 1];
        }
    }
  }
  for (std::size_t v = 0; v < vertices; ++v) referredByOffsets[v + 1] += referredByOffsets[v];
  referredByFaces.assign(referredByOffsets[vertices], kNoFace);
  auto append = [&](std::uint32_t v, std::uint32_t f) {
    std::uint32_t k = referredByOffsets[v];
    while (referredByFaces[k] != kNoFace) ++k;  // the count guarantees a free slot
    referredByFaces[k] = f;
  };

  faces.clear();
  faces.shrink_to_fit();
  faces.reserve(faceCount);
  records.assign(faceCount, BunykFaceRecord<Real>{{}, {{kNoCell, kNoCell}}});
  cellFaces.assign(cells * std::size_t(perCell), kNoFace);
  nonManifoldTriangles = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const int n = cellTriangles(mesh, c, tris);
    for (int t = 0; t < n; ++t) {
      const Tri s = sortedTri(tris[t]);
      const int slot = sameOrientation(tris[t], s) ? 0 : 1;
      // Look the face up among those already referring to its lowest vertex (the paper's way).
      std::uint32_t found = kNoFace;
      for (std::uint32_t k = referredByOffsets[s[0]]; k < referredByOffsets[s[0] + 1]; ++k) {
        const std::uint32_t f = referredByFaces[k];
        if (f == kNoFace) break;
        if (faces[f].v[1] == s[1] && faces[f].v[2] == s[2]) {
          found = f;
          break;
        }
      }
      if (found == kNoFace) {
        found = std::uint32_t(faces.size());
        faces.push_back({{s[0], s[1], s[2]}});
        records[found].cells.cell[slot] = std::uint32_t(c);
        for (std::uint32_t v : s) append(v, found);
      } else {
        // A zero-volume cell may meet its neighbour with the same orientation: take the free slot.
        BunykFaceCells& face = records[found].cells;
        if (face.cell[slot] == kNoCell)
          face.cell[slot] = std::uint32_t(c);
        else if (face.cell[1 - slot] == kNoCell)
          face.cell[1 - slot] = std::uint32_t(c);
        else
          ++nonManifoldTriangles;
      }
      cellFaces[c * std::size_t(perCell) + std::size_t(t)] = found;
    }
  }

  boundaryFaces = 0;
  for (const BunykFaceRecord<Real>& r : records) boundaryFaces += r.cells.boundary();
}

template <class Real>
std::uint64_t BunykTopology<Real>::bytes() const {
  return capacityBytes(faces) + capacityBytes(records) + capacityBytes(cellFaces) + capacityBytes(referredByOffsets) +
         capacityBytes(referredByFaces);
}

template struct BunykTopology<float>;
template struct BunykTopology<double>;

}  // namespace umvr
