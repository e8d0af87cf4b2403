#include "validate.h"

#include <gtest/gtest.h>

#include <cmath>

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

// A unit hex whose top quad is turned by 120° about the vertical axis: every corner tet
// stays positive (orientation alone passes it), but its side quads cross each other.
TEST(Validate, CatchesATwistedHex) {
  GridSpec s;
  s.nx = s.ny = s.nz = 1;
  s.split = GridSplit::Hex;
  Mesh m = makeGrid(s);
  const ValidationReport straight = validateMesh(m);
  EXPECT_TRUE(straight.valid()) << straight.text();
  const double turn = 2.0943951023931953;  // 120°
  for (Vec3& p : m.points) {
    if (p.z < 0.5) continue;
    const double x = p.x - 0.5, y = p.y - 0.5;
    p.x = 0.5 + x * std::cos(turn) - y * std::sin(turn);
    p.y = 0.5 + x * std::sin(turn) + y * std::cos(turn);
  }
  const ValidationReport r = validateMesh(m);
  EXPECT_EQ(r.invertedCells, 0u) << r.text();
  EXPECT_EQ(r.selfIntersectingCells, 1u) << r.text();
  EXPECT_EQ(r.firstSelfIntersectingCell, 0);
  EXPECT_FALSE(r.valid());
  // The non-planar hexes of the hard scenes are not twisted.
  const ValidationReport mild = validateMesh(makeShape("cavity", 4, GridSplit::Hex));
  EXPECT_EQ(mild.selfIntersectingCells, 0u);
}

// A 1e-12 sliver given its own copies of a face's three vertices, lying inside tet 0 on
// the face it shares with tet 1: three cells at one triangle's positions, which only the
// seam check (positions, not ids) sees.
TEST(Validate, CatchesASliverOverlappingAcrossAnUnweldedFace) {
  Mesh m = twoTets();
  m.points.insert(m.points.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1e-12}});
  m.scalars.resize(m.points.size(), 0.0);
  m.cells.insert(m.cells.end(), {5, 6, 7, 8});  // on tet 0's side of face (0,1,2)
  const ValidationReport r = validateMesh(m);
  EXPECT_EQ(r.invertedCells, 0u) << r.text();
  EXPECT_EQ(r.foldedFaces, 0u) << r.text();
  EXPECT_EQ(r.overlappingSeamFaces, 1u) << r.text();
  EXPECT_FALSE(r.valid());
  // Without tet 1, the sliver turned to the other side of the face is a cap: a valid seam.
  m.points[8] = {0.2, 0.2, -1e-12};
  m.cells = {0, 1, 2, 3, 5, 7, 6, 8};
  const ValidationReport seam = validateMesh(m);
  EXPECT_EQ(seam.overlappingSeamFaces, 0u) << seam.text();
}

}  // namespace
}  // namespace umvr
