// ME-Ray — Memory Efficient Ray-casting.
// A. Pina, C. Bentes, R. Farias, "Memory Efficient and Robust Software Implementation of the
// Raycast Algorithm", WSCG 2007 Full Papers Proceedings, pp. 209–216 (ARCHITECTURE.md §4).
//
// Structures (all through the CountingResource, under these names):
//   persistent (prepare, cell_adjacency.h)
//     useSetOffsets      4 B/vertex          useSetCells  16 B/tet (32 B/hex)
//     neighbours         16 B/tet (48 B/hex): neighbour's cell·F + face per triangle
//   per frame (ray_caster.h, entry_lists.h, face_store.h)
//     viewVertices       24 B/vertex         view-space (u, v, z) in double
//     pixelEntryOffsets  4 B/pixel
//     pixelEntries       16 B per entry face of every pixel, sorted by depth
//     faceSlots          16 B/tet (48 B/hex): where each triangle's parameters are, if created
//     faceStore          48 B per face created this frame (created on demand, kept for the frame)
//
// Deviations from the paper:
//   - Degenerate rays (through a vertex, along an edge, in a face plane) are resolved by the
//     suite's exact, consistently perturbed predicate (triangleHit) instead of the paper's
//     case analysis through the Use_Sets: with it a ray is never on an edge or vertex, each cell
//     it meets has one entry and one exit triangle (two of each in a non-convex hex), and
//     neighbours agree. The Use_Set is still built, kept and counted as the paper's structure;
//     here it serves to find the face neighbours in prepare().
//   - A tet's exit is found from the entry triangle by the shared tetExit (the side of p
//     relative to the three edges from the apex), not by intersecting the back faces: the
//     decision is triangleHit's, with two or three orientation tests per cell.
//   - Hex quads are two triangles (the suite's shared split rule), so hex faces are planar per
//     triangle; the paper intersects quads.
//   - The face neighbour stores the neighbour's own face index as well (same 4 bytes), so the
//     walk knows its entry triangle.
//   - Threads (--threads N): tiles of pixels, one face store per thread (README.md, Threads).
#include "meray.h"

#include "face_store.h"
#include "ray_caster.h"

namespace umvr {

std::unique_ptr<Renderer> makeMeRay(Options& options) { return std::make_unique<RayCaster<MeRayFaceStore>>(options); }

}  // namespace umvr
