// Loaders and writers: round trips, every format variant, orientation normalisation, clear
// errors, and the Table 1 counts of the raw datasets (skipped when they are absent).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "data_files.h"
#include "error.h"
#include "mesh_info.h"
#include "mesh_io.h"
#include "synthetic.h"
#include "text_reader.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("umvr_mesh_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  fs::path dir_;
};

void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.cellType, b.cellType);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]) << "point " << i;
    EXPECT_EQ(a.scalars[i], b.scalars[i]) << "scalar " << i;
  }
  EXPECT_EQ(a.cells, b.cells);
}

// An InputError whose message contains `needle`.
template <class F>
void expectInputError(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

Mesh withIrrationalValues(Mesh m) {
  // Values that need all 17 digits, so a lossy writer would be caught.
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    m.points[i] = m.points[i] * (1.0 / 3.0) + Vec3{std::sqrt(2.0), -1e-7, 1e5};
    m.scalars[i] = std::exp(double(i) * 1e-3) / 7.0;
  }
  return m;
}

TEST_F(MeshIo, OffRoundTrip) {
  const Mesh m = withIrrationalValues(makeShape("tunnel", 6, GridSplit::Tet5));
  writeOff(m, path("a.off"));
  expectSameMesh(m, loadOff(path("a.off")));
  expectSameMesh(m, loadMesh(path("a.off")));
}

TEST_F(MeshIo, VtkRoundTripAsciiAndBinary) {
  for (GridSplit split : {GridSplit::Tet5, GridSplit::Tet6, GridSplit::Hex}) {
    const Mesh m = withIrrationalValues(makeShape("cavity", 5, split));
    for (bool binary : {false, true}) {
      SCOPED_TRACE(binary ? "binary" : "ascii");
      const std::string p = path(binary ? "b.vtk" : "a.vtk");
      writeVtk(m, p, binary, "rho");
      expectSameMesh(m, loadVtk(p, ""));
      expectSameMesh(m, loadVtk(p, "rho"));
    }
  }
}

TEST_F(MeshIo, WritersLeaveNoTemporaryFiles) {
  writeVtk(makeShape("cube", 2, GridSplit::Hex), path("h.vtk"), true);
  writeOff(makeShape("cube", 2, GridSplit::Tet5), path("t.off"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"h.vtk", "t.off"}));
  expectInputError([&] { writeOff(makeShape("cube", 2, GridSplit::Hex), path("x.off")); }, "tetrahedra only");
  expectInputError([&] { writeOff(makeShape("cube", 2, GridSplit::Tet5), path("no/such/dir/x.off")); }, "x.off");
}

const char* kOneTetPoints = "0 0 0 0.5\n1 0 0 1\n0 1 0 2\n0 0 1 3\n";

TEST_F(MeshIo, OffCountsOnOneOrTwoLines) {
  const Mesh one = loadOff(write("one.off", std::string("4 1\n") + kOneTetPoints + "0 1 2 3\n"));
  const Mesh two = loadOff(write("two.off", std::string("4\n1\n") + kOneTetPoints + "0 1 2 3\n"));
  const Mesh keyword = loadOff(write("kw.off", std::string("OFF\n4 1\n") + kOneTetPoints + "0 1 2 3"));
  expectSameMesh(one, two);
  expectSameMesh(one, keyword);
  EXPECT_EQ(one.points.size(), 4u);
  EXPECT_EQ(one.cellCount(), 1u);
  EXPECT_EQ(one.scalars[3], 3.0);
}

TEST_F(MeshIo, OrientationNormalisedAndZeroVolumeKept) {
  // Tet 0 is negative (0,2,1,3), tet 1 is flat (four points in the plane z = 0).
  const std::string text = "5 2\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 1 0 0\n0 2 1 3\n0 1 2 4\n";
  const Mesh m = loadOff(write("o.off", text));
  ASSERT_EQ(m.cellCount(), 2u);
  EXPECT_GT(cellVolume(m, 0), 0.0);
  EXPECT_EQ(m.reorientedCells, 1u);
  EXPECT_EQ(m.zeroVolumeCells, 1u);
  EXPECT_EQ(cellVolume(m, 1), 0.0);
  // The same cells through VTK, binary, and a mirrored hex.
  writeVtk(m, path("o.vtk"), true);
  EXPECT_EQ(loadVtk(path("o.vtk"), "").zeroVolumeCells, 1u);
  Mesh hex = makeShape("cube", 1, GridSplit::Hex);
  for (int k = 0; k < 4; ++k) std::swap(hex.cells[std::size_t(k)], hex.cells[std::size_t(k) + 4]);
  writeVtk(hex, path("mirrored.vtk"), false);
  const Mesh back = loadVtk(path("mirrored.vtk"), "");
  EXPECT_EQ(back.reorientedCells, 1u);
  EXPECT_GT(cellVolume(back, 0), 0.0);
}

TEST_F(MeshIo, OffErrorsNameFileAndLine) {
  const std::string p = write("idx.off", std::string("4 1\n") + kOneTetPoints + "0 1 2 4\n");
  expectInputError([&] { loadOff(p); }, "idx.off:6:");
  expectInputError([&] { loadOff(write("nan.off", "4 1\n0 0 0 0\n1 nan 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 3\n")); },
                   "nan.off:3:");
  expectInputError([&] { loadOff(write("extra.off", std::string("4 1\n") + kOneTetPoints + "0 1 2 3\n0 1 2 3\n")); },
                   "extra.off:7: unexpected");
  expectInputError([&] { loadOff(write("empty.off", "")); }, "empty.off: empty file");
  expectInputError([&] { loadOff(write("neg.off", "-4 1\n")); }, "negative");
  expectInputError([&] { loadOff(path("missing.off")); }, "missing.off: no such file");
}

TEST_F(MeshIo, AbsurdCountsFailFastWithoutAllocating) {
  const auto t0 = std::chrono::steady_clock::now();
  expectInputError([&] { loadOff(write("huge.off", "1000000000000 1\n0 0 0 0\n")); }, "huge.off:1:");
  expectInputError([&] { loadOff(write("big.off", "4000000000 4000000000\n0 0 0 0\n")); }, "cannot fit");
  expectInputError([&] { loadVtk(write("big.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
                                                  "POINTS 4000000000 double\n\x01\x02"), ""); },
                   "cannot fit");
  expectInputError([&] { loadVtk(write("bigc.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                                   "POINTS 1 float\n0 0 0\nCELLS 1 4000000000\n"), ""); },
                   "cannot fit");
  expectInputError([&] {
    parseTetgen("4000000000 3 0 0\n1 0 0 0\n", "big.node", "1 4 0\n1 1 1 1 1\n", "big.ele");
  }, "big.node:1:");
  std::string xyz;
  for (std::uint32_t d : {60000u, 60000u, 60000u}) io::appendBigU32(xyz, d);
  xyz += std::string(88, '\0');
  expectInputError([&] { parsePlot3d(xyz, "big.xyz", xyz, "big.q", "density", PlotSplit::Tet5); }, "big.xyz");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

const std::string kVtkHead = "# vtk DataFile Version 3.0\ntest\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kVtkTet =
    "POINTS 4 float\n0 0 0 1 0 0 0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";

TEST_F(MeshIo, VtkFieldArraysAndScalarChoice) {
  const std::string text = kVtkHead + kVtkTet +
                           "CELL_DATA 1\nSCALARS id int 1\nLOOKUP_TABLE default\n7\n"
                           "POINT_DATA 4\nVECTORS v float\n1 2 3 4 5 6 7 8 9 10 11 12\n"
                           "FIELD attributes 3\nvel 3 4 float\n0 0 0 1 1 1 2 2 2 3 3 3\n"
                           "temp 1 4 double\n10 11 12 13\npressure 1 4 float\n-1 -2 -3 -4\n"
                           "SCALARS last float\nLOOKUP_TABLE default\n5 6 7 8\n";
  const std::string p = write("f.vtk", text);
  EXPECT_EQ(loadVtk(p, "").scalars, (std::vector<double>{10, 11, 12, 13}));  // first 1-component array
  EXPECT_EQ(loadVtk(p, "pressure").scalars, (std::vector<double>{-1, -2, -3, -4}));
  EXPECT_EQ(loadVtk(p, "last").scalars, (std::vector<double>{5, 6, 7, 8}));
  LoadOptions o;
  o.scalar = "pressure";
  EXPECT_EQ(loadMesh(p, o).scalars[3], -4);
  expectInputError([&] { loadVtk(p, "nope"); }, "temp, pressure, last");
  expectInputError([&] { loadVtk(p, "vel"); }, "3 components");
}

TEST_F(MeshIo, VtkBinaryFieldArrayAndVersion5) {
  // BINARY: float points, int cells, a FIELD array of big-endian floats.
  std::string b = "# vtk DataFile Version 4.2\nbin\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
  auto f32 = [&](float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    io::appendBigU32(b, u);
  };
  // 0x20 and 0x0a bytes first: binary data must not be mistaken for whitespace.
  const float pts[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (float v : pts) f32(v);
  b += "\nCELLS 1 5\n";
  for (std::uint32_t v : {4u, 0u, 1u, 2u, 3u}) io::appendBigU32(b, v);
  b += "\nCELL_TYPES 1\n";
  io::appendBigU32(b, 10);
  b += "\nPOINT_DATA 4\nFIELD FieldData 1\ndensity 1 4 float\n";
  for (float v : {float(2.5e-38), 32.0f, 10.0f, 9.0f}) f32(v);
  b += "\n";
  const Mesh m = loadVtk(write("b.vtk", b), "density");
  EXPECT_EQ(m.scalars, (std::vector<double>{double(2.5e-38f), 32, 10, 9}));
  // Version 5.1 OFFSETS / CONNECTIVITY layout, ASCII.
  const std::string v5 = "# vtk DataFile Version 5.1\nv5\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                         "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS vtktypeint64\n0 4\n"
                         "CONNECTIVITY vtktypeint64\n0 2 1 3\nCELL_TYPES 1\n10\nPOINT_DATA 4\n"
                         "SCALARS s double 1\nLOOKUP_TABLE default\n1 2 3 4\n";
  const Mesh n = loadVtk(write("v5.vtk", v5), "");
  EXPECT_EQ(n.cellCount(), 1u);
  EXPECT_EQ(n.reorientedCells, 1u);
  EXPECT_EQ(n.scalars[2], 3);
}

TEST_F(MeshIo, VtkRejectsUnsupportedCells) {
  const std::string tri = kVtkHead + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n";
  expectInputError([&] { loadVtk(write("tri.vtk", tri), ""); }, "tri.vtk:10: cell 0 has VTK type 5");
  const Mesh hex = makeShape("cube", 1, GridSplit::Hex);
  std::string mixed = kVtkHead + "POINTS 8 double\n";
  for (const Vec3& p : hex.points) mixed += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  mixed += "CELLS 2 14\n4 0 1 2 4\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 2\n10\n12\nPOINT_DATA 8\nSCALARS s float\n0 1 2 3 4 5 6 7\n";
  // A mix of kinds is split into tets (cell_split.h): the hex into 6, the tet kept.
  EXPECT_EQ(loadVtk(write("mixed.vtk", mixed), "").cellCount(), 7u);
  expectInputError([&] { loadVtk(write("nos.vtk", kVtkHead + kVtkTet), ""); }, "no 1-component point array");
  expectInputError([&] { loadVtk(write("poly.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"), ""); },
                   "POLYDATA");
}

TEST_F(MeshIo, TetgenWithAndWithoutAttribute) {
  // 1-based, one attribute and boundary markers; the second tet has 10 nodes listed.
  const std::string node1 = "# comment\n5 3 1 1\n1 0 0 0 4.5 1\n2 1 0 0 5.5 1\n3 0 1 0 6.5 0\n4 0 0 1 7.5 0\n"
                            "5 1 1 1 8.5 0 # last\n";
  const std::string ele1 = "2 4 1\n1 1 2 3 4 100\n2 2 3 4 5 200\n";
  write("a.node", node1);
  write("a.ele", ele1);
  const Mesh a = loadTetgen(path("a.ele"));
  EXPECT_EQ(a.points.size(), 5u);
  EXPECT_EQ(a.cellCount(), 2u);
  EXPECT_EQ(a.scalars, (std::vector<double>{4.5, 5.5, 6.5, 7.5, 8.5}));
  EXPECT_EQ(a.cells[0], 0u);
  expectSameMesh(a, loadMesh(path("a.node")));
  // 0-based, no attribute: scalar 0.
  write("b.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  write("b.ele", "1 4 0\n0 0 1 2 3\n");
  const Mesh b = loadTetgen(path("b.node"));
  EXPECT_EQ(b.scalars, (std::vector<double>(4, 0.0)));
  EXPECT_EQ(b.cells, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  // Index 0 in a 1-based file is out of range, and a record with a missing column is caught on its line.
  write("c.node", node1);
  write("c.ele", "1 4 0\n1 0 1 2 3\n");
  expectInputError([&] { loadTetgen(path("c.node")); }, "c.ele:2:");
  write("d.node", "4 3 1 0\n0 0 0 0 1\n1 1 0 0\n2 0 1 0 1\n3 0 0 1 1\n");
  write("d.ele", "1 4 0\n0 0 1 2 3\n");
  expectInputError([&] { loadTetgen(path("d.node")); }, "d.node:3:");
  expectInputError([&] { loadTetgen(path("missing.ele")); }, "missing.node: no such file");
}

// A PLOT3D pair for an ni x nj x nk lattice with spacing (1, 2, 3); Q fields are functions of
// the index so the test knows every value.
struct Plot3d {
  std::string xyz, q;
};
Plot3d makePlot3d(int ni, int nj, int nk, bool iblank, std::size_t qPadding) {
  Plot3d p;
  auto f32 = [](std::string& out, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    io::appendBigU32(out, u);
  };
  for (std::string* s : {&p.xyz, &p.q})
    for (int d : {ni, nj, nk}) io::appendBigU32(*s, std::uint32_t(d));
  const int n = ni * nj * nk;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) f32(p.xyz, float(axis == 0 ? i : axis == 1 ? 2 * j : 3 * k));
  if (iblank)
    for (int i = 0; i < n; ++i) io::appendBigU32(p.xyz, i % 3 ? 1u : 0xffffffffu);
  for (float h : {2.95f, 0.0f, 2.1e6f, 1.25f}) f32(p.q, h);
  for (int f = 0; f < 5; ++f)
    for (int i = 0; i < n; ++i) f32(p.q, f == 0 ? 1.0f + float(i) : f == 1 ? 3.0f * (1.0f + float(i)) : f == 2 ? 4.0f * (1.0f + float(i)) : f == 3 ? 0.0f : -float(i));
  p.q += std::string(qPadding, '\0');
  return p;
}

TEST_F(MeshIo, Plot3dSyntheticGrid) {
  for (bool iblank : {false, true}) {
    SCOPED_TRACE(iblank ? "iblank" : "plain");
    const Plot3d p = makePlot3d(4, 3, 3, iblank, 484);
    const std::string xyz = write("g.xyz.bin", p.xyz), q = write("g.q.bin", p.q);
    const Mesh m = loadPlot3d(xyz, q, "density", PlotSplit::Tet5);
    EXPECT_EQ(m.points.size(), 36u);
    EXPECT_EQ(m.cellCount(), 3u * 2 * 2 * 5);
    EXPECT_EQ(m.zeroVolumeCells, 0u);
    EXPECT_EQ(m.points[5], (Vec3{1, 2, 0}));  // i = 1, j = 1, k = 0
    EXPECT_EQ(m.scalars[5], 6.0);
    // The same lattice built in code gives the same Table 1 row.
    GridSpec spec;
    spec.nx = 3, spec.ny = 2, spec.nz = 2;
    spec.hi = {3, 4, 6};
    const MeshInfo want = computeMeshInfo(makeGrid(spec)), got = computeMeshInfo(m);
    EXPECT_EQ(got.faces, want.faces);
    EXPECT_EQ(got.boundaryFaces, want.boundaryFaces);
    EXPECT_EQ(got.nonManifoldFaces, 0u);
    const Mesh v = loadPlot3d(xyz, q, "velocity", PlotSplit::Hex);
    EXPECT_EQ(v.cellType, CellType::Hex);
    EXPECT_EQ(v.cellCount(), 12u);
    EXPECT_DOUBLE_EQ(v.scalars[7], 5.0);  // |(3, 4, 0) (1 + i)| / (1 + i)
    EXPECT_EQ(loadPlot3d(xyz, q, "q4", PlotSplit::Tet5).scalars[7], -7.0);
    LoadOptions o;
    o.qFile = q;
    o.scalar = "q1";
    EXPECT_EQ(loadMesh(xyz, o).scalars[2], 9.0);
  }
}

TEST_F(MeshIo, Plot3dErrors) {
  const Plot3d p = makePlot3d(3, 3, 2, false, 0);
  auto load = [&](const std::string& xyz, const std::string& q, const std::string& s = "density") {
    return parsePlot3d(xyz, "g.xyz", q, "g.q", s, PlotSplit::Tet5);
  };
  EXPECT_NO_THROW(load(p.xyz, p.q));
  expectInputError([&] { load(p.xyz.substr(0, p.xyz.size() - 1), p.q); }, "g.xyz: truncated");
  expectInputError([&] { load(p.xyz, p.q.substr(0, p.q.size() - 3)); }, "g.q: truncated");
  expectInputError([&] { load(p.xyz, p.q + std::string(7, '\0') + "x"); }, "non-zero byte");
  expectInputError([&] { load(p.xyz, makePlot3d(3, 2, 3, false, 0).q); }, "does not match the XYZ grid 3x3x2");
  expectInputError([&] { load(p.xyz, p.q, "pressure"); }, "--scalar");
  std::string nan = p.xyz;
  nan.replace(12 + 4 * 20, 4, "\x7f\xc0\x00\x00", 4);
  expectInputError([&] { load(nan, p.q); }, "byte offset 92: Y of point 2 is not finite");
  std::string little = p.xyz;
  little.replace(0, 12, std::string("\x03\x00\x00\x00\x03\x00\x00\x00\x02\x00\x00\x00", 12));
  expectInputError([&] { load(little, p.q); }, "little-endian");
  expectInputError([&] { load("", p.q); }, "empty file");
}

// ---- Table 1 rows of the raw datasets (SOURCES.md checksums) ----

std::optional<std::string> raw(const std::string& rel, const std::string& sha) { return findRawFile(rel, sha); }

TEST(MeshIoRaw, BluntFinFiveTets) {
  const auto xyz = raw("blunt/bluntfinxyz.bin", "b0748b066152c7001d2979245e729da32b44eb6f171b0c49cf6ed0eb84fe0e6a");
  const auto q = raw("blunt/bluntfinq.bin", "1fa8642d08f6bbbda6a7bc95571a06ec26afa8abac556a7330bfc74b60899397");
  if (!xyz || !q) GTEST_SKIP() << "Blunt Fin raw files not found (UMVR_DATA_DIR or ../shared/datasets/raw)";
  const Mesh m = loadPlot3d(*xyz, *q, "density", PlotSplit::Tet5);
  const MeshInfo i = computeMeshInfo(m);
  EXPECT_EQ(i.vertices, 40960u);
  EXPECT_EQ(i.tets, 187395u);
  EXPECT_EQ(i.faces, 381548u);
  EXPECT_EQ(i.boundaryFaces, 13516u);
  EXPECT_EQ(i.zeroVolumeCells, 77u);
  EXPECT_NEAR(i.scalarMin, 0.1926, 1e-4);
  EXPECT_NEAR(i.scalarMax, 4.9775, 1e-4);
}

TEST(MeshIoRaw, LoxPostFiveTets) {
  const auto xyz = raw("post/postxyz.bin", "578733b095c9a4776ad35c11c0e0f95a563bd7e9da0922045620c09991992da6");
  const auto q = raw("post/postq.bin", "25ac2ed16d9df263541f3daa1ddda097210f31ca73b192cbac9d5182c042adfb");
  if (!xyz || !q) GTEST_SKIP() << "LOx Post raw files not found (UMVR_DATA_DIR or ../shared/datasets/raw)";
  const MeshInfo i = computeMeshInfo(loadPlot3d(*xyz, *q, "velocity", PlotSplit::Tet5));
  EXPECT_EQ(i.vertices, 109744u);
  EXPECT_EQ(i.tets, 513375u);
  EXPECT_EQ(i.faces, 1040588u);
  EXPECT_EQ(i.boundaryFaces, 27676u);
}

TEST(MeshIoRaw, SpxOff) {
  const auto off = raw("spx/spx.off", "ada69380ad41c20078909b8c0c61271a631b1d620d6f9f00d774e1b95b6ed281");
  if (!off) GTEST_SKIP() << "SPX raw file not found (UMVR_DATA_DIR or ../shared/datasets/raw)";
  const Mesh m = loadOff(*off);
  const MeshInfo i = computeMeshInfo(m);
  EXPECT_EQ(i.vertices, 2896u);
  EXPECT_EQ(i.tets, 12936u);
  EXPECT_EQ(i.faces, 27252u);
  EXPECT_EQ(i.boundaryFaces, 2760u);
  EXPECT_EQ(m.reorientedCells, 12924u);  // SOURCES.md: 12,924 negative, 12 positive
  EXPECT_DOUBLE_EQ(i.scalarMin, 0.2);
  EXPECT_DOUBLE_EQ(i.scalarMax, 1.0);
}

}  // namespace
}  // namespace umvr
