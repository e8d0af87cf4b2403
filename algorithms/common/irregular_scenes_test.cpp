#include "irregular_scenes.h"

#include <gtest/gtest.h>

namespace umvr {
namespace {

TEST(IrregularScenes, CellsAreWhatTheNamesSay) {
  EXPECT_EQ(cappedTripod(0, false).zeroVolumeCells, 1u);
  EXPECT_EQ(cappedTripod(0, true).zeroVolumeCells, 1u);
  const Mesh sliver = cappedTripod(1e-12, false);
  EXPECT_EQ(sliver.zeroVolumeCells, 0u);
  EXPECT_EQ(sliver.reorientedCells, 0u) << "the sliver must be given in its positive order";
  // The seam: two 2x2x2 hex grids of 27 vertices each, nine of them at shared positions.
  const Mesh pair = unweldedPair(2, GridSplit::Hex);
  EXPECT_EQ(pair.points.size(), 54u);
  EXPECT_EQ(pair.cellCount(), 16u);
  for (const HardScene& s : irregularScenes(16)) {
    EXPECT_EQ(s.view.imageWidth, 16) << s.name;
    EXPECT_GT(s.mesh.cellCount(), 0u) << s.name;
  }
}

}  // namespace
}  // namespace umvr
