// UseSet::neighbour against a brute-force search over every cell.
#include "use_set.h"

#include <gtest/gtest.h>

#include <memory_resource>

#include "cell_topology.h"
#include "synthetic.h"

namespace umvr {
namespace {

TEST(UseSet, NeighbourIsTheOnlyOtherCellWithTheFace) {
  for (const GridSplit split : {GridSplit::Tet5, GridSplit::Tet6, GridSplit::Hex}) {
    const Mesh m = makeShape("cavity", 6, split);
    std::pmr::monotonic_buffer_resource pool;
    const UseSet use(m, &pool, &pool);
    std::uint64_t interior = 0;
    for (std::uint32_t c = 0; c < m.cellCount(); ++c) {
      Tri tris[12];
      const int n = cellTriangles(m, c, tris);
      for (int t = 0; t < n; ++t) {
        std::uint32_t want = UseSet::kNoCell;
        for (std::uint32_t o = 0; o < m.cellCount(); ++o)
          if (o != c && cellHasTriangle(m, o, tris[t])) {
            ASSERT_EQ(want, UseSet::kNoCell) << "two cells across one face";
            want = o;
          }
        ASSERT_EQ(use.neighbour(m, c, tris[t]), want) << "cell " << c << " face " << t;
        interior += want != UseSet::kNoCell;
      }
    }
    EXPECT_GT(interior, 0u);
  }
}

}  // namespace
}  // namespace umvr
