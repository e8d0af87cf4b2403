#include "cell_split.h"

#include <gtest/gtest.h>

#include <cmath>

#include "error.h"
#include "mesh_info.h"

namespace umvr {

// A hex [0,1]^3, two wedges filling [1,2]x[0,1]^2 (split along the diagonal 1-6 of their
// shared quad, which is the one the smallest-index rule picks), a pyramid on the hex's top
// and a tet on one pyramid face: every kind, conforming, volume 2 + 1/6 + tet.
Mesh mixedPoints() {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
              {2, 0, 0}, {2, 1, 0}, {2, 0, 1}, {2, 1, 1}, {0.5, 0.5, 1.5}, {0.5, -0.5, 1.1}};
  m.scalars.assign(m.points.size(), 0.0);
  for (std::size_t i = 0; i < m.points.size(); ++i) m.scalars[i] = double(i) / 13.0;
  return m;
}

CellList mixedCells() {
  CellList c;
  c.add(VtkCellType::Hex, {0, 1, 2, 3, 4, 5, 6, 7});
  c.add(VtkCellType::Wedge, {1, 2, 6, 8, 9, 11});   // (y,z) = (0,0) (1,0) (1,1)
  c.add(VtkCellType::Wedge, {1, 6, 5, 8, 11, 10});  // (y,z) = (0,0) (1,1) (0,1)
  c.add(VtkCellType::Pyramid, {4, 5, 6, 7, 12});
  c.add(VtkCellType::Tet, {4, 5, 12, 13});
  return c;
}

double totalVolume(const Mesh& m) {
  double v = 0;
  for (std::size_t c = 0; c < m.cellCount(); ++c) v += cellVolume(m, c);
  return v;
}

TEST(CellSplit, MixedCellsSplitConformingly) {
  Mesh m = mixedPoints();
  std::vector<std::uint64_t> from;
  const CellSplitReport r = assembleCells(m, mixedCells(), "mixed", &from);
  finalizeMesh(m, "mixed");
  EXPECT_EQ(m.cellType, CellType::Tet);
  EXPECT_EQ(r.hexTets, 6u);
  EXPECT_EQ(r.wedgeTets, 6u);
  EXPECT_EQ(r.pyramidTets, 2u);
  EXPECT_EQ(r.tetsMade, 15u);
  ASSERT_EQ(m.cellCount(), 15u);
  EXPECT_EQ(from.front(), 0u);
  EXPECT_EQ(from.back(), 4u);
  EXPECT_EQ(m.zeroVolumeCells, 0u);
  EXPECT_EQ(m.cellNote, "split into 15 tets (1 hexahedron into 6, 2 wedges into 6, 1 pyramid into 2, 1 tetrahedron kept)");
  const double tet = std::abs(tetVolume6(m.points[4], m.points[5], m.points[12], m.points[13])) / 6;
  EXPECT_NEAR(totalVolume(m), 2 + 1.0 / 6 + tet, 1e-12);
  // Conforming: the outer surface only (8 hex + 10 wedge + 3 pyramid + 3 tet triangles); a
  // quad split two ways would leave its four halves on the boundary.
  const MeshInfo info = computeMeshInfo(m);
  EXPECT_EQ(info.boundaryFaces, 24u);
  EXPECT_EQ(info.nonManifoldFaces, 0u);
}

TEST(CellSplit, ProperTetsOrHexesAreKept) {
  Mesh m = mixedPoints();
  CellList hexes;
  hexes.add(VtkCellType::Hex, {0, 1, 2, 3, 4, 5, 6, 7});
  const CellSplitReport r = assembleCells(m, hexes, "hex");
  EXPECT_EQ(m.cellType, CellType::Hex);
  EXPECT_EQ(m.cells, hexes.ids);
  EXPECT_EQ(r.tetsMade, 0u);
  EXPECT_EQ(m.cellNote, "");
}

// Hexes with collapsed nodes become the cells they are; the volume is that of the real cell.
TEST(CellSplit, CollapsedHexesBecomeTheirRealCells) {
  struct Case {
    std::initializer_list<std::uint32_t> ids;
    std::size_t tets;
    double volume;
    std::uint64_t CellSplitReport::*kind;
  };
  const Case cases[] = {
      {{0, 1, 2, 3, 12, 12, 12, 12}, 2, 1.5 / 3, &CellSplitReport::pyramids},  // top to a point
      {{0, 1, 2, 2, 4, 5, 6, 6}, 3, 0.5, &CellSplitReport::wedges},            // two edges
      {{0, 1, 2, 2, 4, 4, 4, 4}, 1, 1.0 / 6, &CellSplitReport::tets},          // a tet
  };
  for (const Case& k : cases) {
    Mesh m = mixedPoints();
    CellList c;
    c.add(VtkCellType::Hex, k.ids);
    const CellSplitReport r = assembleCells(m, c, "collapsed");
    finalizeMesh(m, "collapsed");
    EXPECT_EQ(m.cellCount(), k.tets);
    EXPECT_EQ(r.*k.kind, 1u);
    EXPECT_EQ(r.collapsed, 1u);
    EXPECT_NEAR(totalVolume(m), k.volume, 1e-12);
    EXPECT_EQ(m.zeroVolumeCells, 0u);
    EXPECT_NE(m.cellNote.find("1 cell with repeated vertex ids"), std::string::npos) << m.cellNote;
  }
}

void expectRefused(VtkCellType t, std::initializer_list<std::uint32_t> ids, const std::string& part) {
  Mesh m = mixedPoints();
  CellList c;
  c.add(VtkCellType::Tet, {0, 1, 3, 4});
  c.add(t, ids);
  try {
    assembleCells(m, c, "bad.vtu");
    ADD_FAILURE() << "accepted; expected " << part;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.vtu: cell 1 ", 0), 0u) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(CellSplit, RefusesWhatCollapsesToNoCell) {
  expectRefused(VtkCellType::Tet, {0, 1, 1, 4}, "flat shape");
  expectRefused(VtkCellType::Hex, {0, 1, 2, 3, 0, 1, 2, 3}, "flat shape");  // bottom = top
  expectRefused(VtkCellType::Hex, {0, 0, 2, 3, 4, 5, 6, 7}, "7 vertices");   // one edge
  expectRefused(VtkCellType::Hex, {0, 1, 0, 3, 4, 5, 6, 7}, "folds a face");  // a diagonal
  expectRefused(VtkCellType::Pyramid, {4, 5, 6, 7, 4}, "flat shape");
  expectRefused(VtkCellType::Wedge, {0, 1, 2, 0, 1, 2}, "flat shape");
  expectRefused(VtkCellType::Hex, {0, 1, 2, 3, 4, 5}, "has 6 vertex ids, not 8");
  Mesh m = mixedPoints();
  CellList c;
  c.types = {5};
  c.offsets = {0, 3};
  c.ids = {0, 1, 2};
  EXPECT_THROW(assembleCells(m, c, "x"), InputError);
}

// A hex whose corner 6 is pushed in towards vertex 3 is concave and not star-shaped from
// vertex 0, the apex of its split: coned from it, some tets would turn inside out and overlap
// the others. Refused with the file and the cell; the same hex given inside out (all its tets
// turn one way, the loader reorients them) is split as before.
TEST(CellSplit, RefusesACellWhoseTetsWouldTurnBothWays) {
  Mesh m = mixedPoints();
  m.points[6] = {0.2, 0.9, 0.2};
  try {
    assembleCells(m, mixedCells(), "dented.vtk");
    ADD_FAILURE() << "a cell not star-shaped from its apex was split";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("dented.vtk"), std::string::npos) << what;
    EXPECT_NE(what.find("cell 0 (hexahedron, ids 0 1 2 3 4 5 6 7) is not star-shaped from its vertex 0"),
              std::string::npos)
        << what;
  }
  Mesh mirrored = mixedPoints();
  CellList cells;
  cells.add(VtkCellType::Hex, {4, 5, 6, 7, 0, 1, 2, 3});
  cells.add(VtkCellType::Tet, {4, 5, 12, 13});
  assembleCells(mirrored, cells, "mirrored.vtk");
  finalizeMesh(mirrored, "mirrored.vtk");
  EXPECT_EQ(mirrored.reorientedCells, 6u);
  const double tet = std::abs(tetVolume6(mirrored.points[4], mirrored.points[5], mirrored.points[12], mirrored.points[13])) / 6;
  EXPECT_NEAR(totalVolume(mirrored), 1 + tet, 1e-12);
}

// Issue 12.3: a tet or hex mesh built by any loader that repeats an id is refused with the
// cell number, not rendered wrong.
TEST(CellSplit, FinalizeMeshRefusesRepeatedIds) {
  Mesh m = mixedPoints();
  m.cells = {0, 1, 3, 4, 0, 1, 1, 4};
  try {
    finalizeMesh(m, "t.off");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.off: cell 1 repeats vertex id 1");
  }
  m.cellType = CellType::Hex;
  m.cells = {0, 1, 2, 3, 4, 5, 6, 6};
  EXPECT_THROW(finalizeMesh(m, "h.vtk"), InputError);
}

}  // namespace umvr
