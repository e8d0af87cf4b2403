// EME-Ray — Enhanced Memory Efficient Ray-casting.
// A. Pina, C. Bentes, R. Farias, "Memory Efficient and Robust Software Implementation of the
// Raycast Algorithm", WSCG 2007 Full Papers Proceedings, pp. 209–216 (ARCHITECTURE.md §4).
//
// ME-Ray without the face store: the traversal is ME-Ray's (algorithms/meray/ray_caster.h,
// instantiated here with EmeRayFaceRecompute), and face parameters are recomputed every time
// a face is needed.
//
// Structures (all through the CountingResource, under these names):
//   persistent (prepare)  useSetOffsets 4 B/vertex, useSetCells 16 B/tet (32 B/hex),
//                         neighbours 16 B/tet (48 B/hex)
//   per frame             viewVertices 24 B/vertex, pixelEntryOffsets 4 B/pixel,
//                         pixelEntries 16 B per (pixel, entry face)
//   statistics only       statsFaceCounts 4 B per cell triangle, in statistics frames only
//                         (Renderer::setStatistics; `umvr run --statistics`)
//
// Deviations from the paper: those of ME-Ray (meray.cpp): degeneracies resolved by the exact
// perturbed predicate rather than through the Use_Sets, quads as two triangles, the neighbour
// array holding the neighbour's face index; with --threads N, tiles of pixels (ME-Ray's).
#include "emeray.h"

#include "../meray/ray_caster.h"
#include "face_recompute.h"

namespace umvr {

std::unique_ptr<Renderer> makeEmeRay(Options& options) {
  return std::make_unique<RayCaster<EmeRayFaceRecompute>>(options);
}

}  // namespace umvr
