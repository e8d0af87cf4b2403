// Valid meshes that are not structured lattices, each hard for a known reason: zero-volume
// cells whose coplanar faces carry different scalars, 1e-12 slivers, and unwelded seams
// (parts that share positions but not vertex ids, so a ray leaves one part through a
// boundary face and re-enters the next at the same depth). The agreement tests run every
// robust algorithm on them beside hardScenes().
#pragma once
#include <vector>

#include "hard_scenes.h"
#include "synthetic.h"

namespace umvr {

std::vector<HardScene> irregularScenes(int imageSize = 32);

// Three tets around the interior point Q of the triangle ABC (z = 0) with apex P above, and a
// fourth tet ABCQ lifted by `lift` at Q: flat when lift is 0, a sliver when it is 1e-12. The
// scalar at Q differs from the plane through A, B, C, so the faces meeting at z = 0 carry
// different scalars. `flatFirst` lists the flat cell before the others.
Mesh cappedTripod(double lift, bool flatFirst);

// Two n³ grids side by side (x in [0, 1] and [1, 2]) with their own vertex ids: an unwelded
// seam at x = 1. The scalar is one linear field of position, so it is continuous across.
Mesh unweldedPair(int n, GridSplit split);

}  // namespace umvr
