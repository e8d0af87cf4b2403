// The image footprint of a set of cells: the pixels whose centre rays cross at least one of
// them. `umvr folds` uses it to tell whether the pixels where two renderers disagree are the
// pixels over a mesh defect (the cells on either side of a folded face), where overlapping
// cells make "the" integral along a ray ill-defined and each traversal legitimately differs.
#pragma once
#include <cstdint>
#include <vector>

#include "../algorithms/common/mesh.h"
#include "../algorithms/common/view.h"

namespace umvr {

// One byte per pixel, row-major, 1 where the pixel centre lies in the convex hull of one of
// the cells' projected vertices (boundary included).
std::vector<std::uint8_t> cellFootprint(const Mesh& mesh, const View& view, const std::vector<std::uint64_t>& cells);

}  // namespace umvr
