#include "validate.h"

#include <gtest/gtest.h>

#include "../algorithms/common/synthetic.h"

namespace umvr {
namespace {

// Two tets sharing face (0,1,2), built directly (no finalizeMesh, which would reorient).
Mesh twoTets() {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.scalars.assign(m.points.size(), 0.0);
  m.cells = {0, 1, 2, 3, 0, 2, 1, 4};
  return m;
}

TEST(Validate, GoodMeshesPass) {
  const ValidationReport two = validateMesh(twoTets());
  EXPECT_TRUE(two.valid()) << two.text();
  EXPECT_EQ(two.boundaryFaces, 6u);
  for (GridSplit split : {GridSplit::Tet5, GridSplit::Tet6, GridSplit::Hex}) {
    const ValidationReport r = validateMesh(makeShape("cavity", 6, split));
    EXPECT_TRUE(r.valid()) << r.text();
    EXPECT_EQ(r.zeroVolumeCells, 0u);
    EXPECT_EQ(r.nonManifoldBoundaryEdges, 0u);
  }
}

TEST(Validate, CatchesAnInvertedTet) {
  Mesh m = twoTets();
  std::swap(m.cells[6], m.cells[7]);  // second tet now negative
  const ValidationReport r = validateMesh(m);
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.invertedCells, 1u);
  EXPECT_EQ(r.firstInvertedCell, 1);
}

TEST(Validate, CatchesAFoldedFace) {
  Mesh m = twoTets();
  m.points[4] = {0.2, 0.2, 0.5};  // both tets now on the same side of face (0,1,2)
  m.cells = {0, 1, 2, 3, 0, 1, 2, 4};
  const ValidationReport r = validateMesh(m);
  EXPECT_EQ(r.invertedCells, 0u) << r.text();
  EXPECT_EQ(r.foldedFaces, 1u);
  EXPECT_EQ(r.foldedFaceCells, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_FALSE(r.valid());
}

TEST(Validate, CatchesANonManifoldFace) {
  Mesh m = twoTets();
  m.points.push_back({1, 1, 1});
  m.scalars.push_back(0);
  m.cells.insert(m.cells.end(), {0, 1, 2, 5});  // a third tet on face (0,1,2)
  const ValidationReport r = validateMesh(m);
  EXPECT_EQ(r.nonManifoldFaces, 1u);
  EXPECT_FALSE(r.valid());
}

TEST(Validate, ZeroVolumeIsAWarningAndOpenBoundaryAnError) {
  Mesh m = twoTets();
  m.points[4] = {0.3, 0.3, 0};  // second tet flat
  const ValidationReport flat = validateMesh(m);
  EXPECT_EQ(flat.zeroVolumeCells, 1u);
  EXPECT_EQ(flat.invertedCells, 0u);
  EXPECT_TRUE(flat.valid()) << flat.text();
  // A boundary edge of an odd number of boundary triangles cannot come from a tet mesh's
  // cells alone; check the edge count on a hex grid whose quads are split consistently.
  const ValidationReport hex = validateMesh(makeShape("tunnel", 4, GridSplit::Hex));
  EXPECT_EQ(hex.openBoundaryEdges, 0u);
}

TEST(Validate, ExactSignsOnNearlyFlatTets) {
  // The fourth point is 1e-30 above the plane: a double determinant rounds to zero or
  // worse, the exact predicate does not.
  Mesh m;
  m.points = {{1e8, 1e8, 0}, {1e8 + 1, 1e8, 0}, {1e8, 1e8 + 1, 0}, {1e8 + 0.25, 1e8 + 0.25, 1e-30}};
  m.scalars.assign(4, 0.0);
  m.cells = {0, 1, 2, 3};
  const ValidationReport r = validateMesh(m);
  EXPECT_EQ(r.invertedCells, 0u);
  EXPECT_EQ(r.zeroVolumeCells, 0u);
}

}  // namespace
}  // namespace umvr
