// .vtu files written by VTK's own writer in every encoding, with every cell kind and several
// arrays, read back through loadVtu and rendered by every algorithm against the reference.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "common/error.h"
#include "common/mesh_io.h"
#include "common/paraview_tf.h"
#include "common/registry.h"
#include "reference/compare.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

enum class Encoding { Ascii, Binary, BinaryZlib, AppendedRaw, AppendedBase64, AppendedZlib };
const char* name(Encoding e) {
  static const char* n[] = {"ascii", "binary", "binary_zlib", "appended_raw", "appended_base64", "appended_zlib"};
  return n[int(e)];
}

struct Cell {
  int type;
  std::vector<vtkIdType> ids;
};

// Points of cell_split_test's mixed mesh: a hex, two wedges, a pyramid and a tet.
const std::vector<Vec3> kPoints = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},   {0, 1, 0},      {0, 0, 1},
                                   {1, 0, 1}, {1, 1, 1}, {0, 1, 1},   {2, 0, 0},      {2, 1, 0},
                                   {2, 0, 1}, {2, 1, 1}, {0.5, 0.5, 1.5}, {0.5, -0.5, 1.1}};
const std::vector<Cell> kMixed = {{12, {0, 1, 2, 3, 4, 5, 6, 7}}, {13, {1, 2, 6, 8, 9, 11}},
                                  {13, {1, 6, 5, 8, 11, 10}},     {14, {4, 5, 6, 7, 12}},
                                  {10, {4, 5, 12, 13}}};
// The same volume as two hexes, a pyramid and a wedge, all written as hexes with collapsed
// nodes (the form exporters write them in) next to a proper hex.
const std::vector<Cell> kCollapsed = {{12, {0, 1, 2, 3, 4, 5, 6, 7}},
                                      {12, {1, 8, 9, 2, 5, 10, 11, 6}},
                                      {12, {4, 5, 6, 7, 12, 12, 12, 12}},
                                      {12, {4, 5, 12, 12, 13, 13, 13, 13}}};

double temperature(const Vec3& p) { return 0.2 + 0.1 * p.x + 0.2 * p.y + 0.15 * p.z; }

class Vtu : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("umvr_vtu_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Arrays: a vector first (so the default must skip it), the scalar, and a cell array.
  std::string write(const std::vector<Cell>& cells, Encoding e) const {
    vtkNew<vtkUnstructuredGrid> grid;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const Vec3& p : kPoints) points->InsertNextPoint(p.x, p.y, p.z);
    grid->SetPoints(points);
    for (const Cell& c : cells) grid->InsertNextCell(c.type, vtkIdType(c.ids.size()), c.ids.data());
    vtkNew<vtkDoubleArray> velocity, temp, density;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    temp->SetName("temperature");
    for (const Vec3& p : kPoints) {
      velocity->InsertNextTuple3(p.x, 2 * p.y, 0.5);
      temp->InsertNextValue(temperature(p));
    }
    density->SetName("density");
    for (std::size_t c = 0; c < cells.size(); ++c) density->InsertNextValue(1.0 + double(c));
    grid->GetPointData()->AddArray(velocity);
    grid->GetPointData()->AddArray(temp);
    grid->GetCellData()->AddArray(density);
    const std::string path = (dir_ / (std::string(name(e)) + ".vtu")).string();
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(grid);
    switch (e) {
      case Encoding::Ascii: w->SetDataModeToAscii(); w->SetCompressorTypeToNone(); break;
      case Encoding::Binary: w->SetDataModeToBinary(); w->SetCompressorTypeToNone(); break;
      case Encoding::BinaryZlib: w->SetDataModeToBinary(); w->SetCompressorTypeToZLib(); break;
      case Encoding::AppendedRaw: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToNone(); break;
      case Encoding::AppendedBase64: w->SetDataModeToAppended(); w->EncodeAppendedDataOn(); w->SetCompressorTypeToNone(); break;
      case Encoding::AppendedZlib: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToZLib(); break;
    }
    EXPECT_EQ(w->Write(), 1) << path;
    return path;
  }
  fs::path dir_;
};

const Encoding kAll[] = {Encoding::Ascii, Encoding::Binary, Encoding::BinaryZlib,
                         Encoding::AppendedRaw, Encoding::AppendedBase64, Encoding::AppendedZlib};

TEST_F(Vtu, EveryEncodingReadsTheSameMesh) {
  const Mesh ascii = loadVtu(write(kMixed, Encoding::Ascii), "");
  EXPECT_EQ(ascii.cellType, CellType::Tet);
  EXPECT_EQ(ascii.cellCount(), 15u);
  EXPECT_EQ(ascii.scalarNote,
            "point array 'temperature' (point arrays: velocity, temperature; cell arrays: density)");
  EXPECT_NE(ascii.cellNote.find("2 wedges into 6"), std::string::npos) << ascii.cellNote;
  for (std::size_t i = 0; i < kPoints.size(); ++i) EXPECT_NEAR(ascii.scalars[i], temperature(kPoints[i]), 1e-12);
  for (Encoding e : kAll) {
    const Mesh m = loadVtu(write(kMixed, e), "");
    EXPECT_EQ(m.cells, ascii.cells) << name(e);
    ASSERT_EQ(m.points.size(), ascii.points.size()) << name(e);
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      EXPECT_NEAR(length(m.points[i] - ascii.points[i]), 0, 1e-12) << name(e);
      EXPECT_NEAR(m.scalars[i], ascii.scalars[i], 1e-12) << name(e);
    }
  }
}

TEST_F(Vtu, ScalarByNameVectorsAndCellData) {
  const std::string path = write(kMixed, Encoding::AppendedZlib);
  const Mesh v = loadVtu(path, "velocity");
  EXPECT_NEAR(v.scalars[6], std::sqrt(1 + 4 + 0.25), 1e-12);
  EXPECT_NE(v.scalarNote.find("magnitude of its 3 components"), std::string::npos) << v.scalarNote;
  const Mesh d = loadVtu(path, "density");
  EXPECT_NE(d.scalarNote.find("cell array 'density', volume-weighted"), std::string::npos) << d.scalarNote;
  EXPECT_NEAR(d.scalars[0], 1.0, 1e-12);  // only the hex (density 1) holds vertex 0
  EXPECT_NEAR(d.scalars[9], 2.0, 1e-12);  // only the first wedge holds vertex 9
  // Vertex 12: the pyramid (volume 1/6, density 4) and the tet (density 5).
  const double tet = std::abs(tetVolume6(kPoints[4], kPoints[5], kPoints[12], kPoints[13])) / 6;
  EXPECT_NEAR(d.scalars[12], (4.0 / 6 + 5 * tet) / (1.0 / 6 + tet), 1e-12);
  try {
    loadVtu(path, "pressure");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no point or cell array named 'pressure' (point arrays: velocity, "
                                            "temperature; cell arrays: density)");
  }
}

// Every algorithm within 1e-6 of the reference (ARCHITECTURE.md §4), with the default preset
// or the given transfer function.
void expectEveryAlgorithmMatches(const Mesh& mesh, const std::string& what,
                                 const std::optional<TransferFunction>& tf = std::nullopt) {
  HardScene scene;
  scene.name = what;
  scene.mesh = mesh;
  scene.view = fitView(mesh, {-0.31, -0.43, -1}, {0, 1, 0}, 24, 24);
  const auto [lo, hi] = mesh.scalarRange();
  scene.tf = tf ? *tf : TransferFunction::preset("default", lo, hi, 1.0);
  int algorithmsCompared = 0;
  for (const auto& a : algorithms()) {
    if (a.key == "reference") continue;
    CountingResource memory;
    // Bunyk defaults to float (its paper's); compare the walk, not the rounding.
    auto r = createRenderer(a.key, a.key == "bunyk" ? Options::parse({"precision=double"}) : Options{});
    const Agreement agreement = compareWithReference(*r, memory, scene);
    EXPECT_EQ(agreement.image.nanPixels(), 0u) << a.key << " on " << what;
    EXPECT_LE(agreement.maxAbsDiff, 1e-6) << a.key << " on " << what;
    EXPECT_EQ(agreement.stats.unresolvedPixels, 0u) << a.key << " on " << what;
    // Not two empty images: the volume covers part of the frame and is seen there.
    const std::vector<float>& ref = agreement.referenceImage.data();
    float alphaMax = 0;
    for (std::size_t k = 3; k < ref.size(); k += 4) alphaMax = std::max(alphaMax, ref[k]);
    EXPECT_GT(alphaMax, 0.05f) << what;
    ++algorithmsCompared;
  }
  EXPECT_EQ(algorithmsCompared, 5) << "VF-Ray, Bunyk, ME-Ray, EME-Ray and ZSweep";
}

TEST_F(Vtu, EveryAlgorithmMatchesTheReferenceOnMixedCells) {
  expectEveryAlgorithmMatches(loadVtu(write(kMixed, Encoding::AppendedBase64), ""), "mixed cells");
  expectEveryAlgorithmMatches(loadVtu(write(kMixed, Encoding::Binary), "density"), "mixed cells, cell data");
}

// Issue 15's "done when": a mixed-cell .vtu (hex, wedges, pyramid, tet) in every encoding
// VTK's writer has, with a ParaView transfer-function preset (.json, read as `--tf x.json` is),
// renders with every algorithm like the reference. Bunyk runs in double precision here: its
// paper's single precision rounds the depths (a fault of the paper's, see
// irregular_agreement_test), and this checks the walk.
TEST_F(Vtu, EveryEncodingWithAParaViewPresetMatchesTheReference) {
  // Temperature spans [0.2, 0.75] on kPoints; opacities as ParaView's editor exports them.
  const std::string preset = (dir_ / "temperature.json").string();
  std::ofstream(preset) << R"([{"ColorSpace": "RGB", "Name": "temperature", "NanColor": [1, 1, 0],
    "RGBPoints": [0.2, 0.23, 0.299, 0.754,  0.475, 0.865, 0.865, 0.865,  0.75, 0.706, 0.016, 0.15],
    "Points": [0.2, 0.0, 0.5, 0.0,  0.4, 0.3, 0.5, 0.0,  0.75, 0.9, 0.5, 0.0]}])";
  const TransferFunction tf = loadParaViewPreset(preset, 0.5);
  for (Encoding e : kAll) expectEveryAlgorithmMatches(loadVtu(write(kMixed, e), ""), name(e), tf);
}

TEST_F(Vtu, EveryAlgorithmMatchesTheReferenceOnCollapsedHexes) {
  const Mesh m = loadVtu(write(kCollapsed, Encoding::AppendedZlib), "");
  EXPECT_NE(m.cellNote.find("2 cells with repeated vertex ids"), std::string::npos) << m.cellNote;
  EXPECT_EQ(m.zeroVolumeCells, 0u);
  expectEveryAlgorithmMatches(m, "collapsed hexes");
}

TEST_F(Vtu, CollapsedToNoCellIsRefusedWithTheCellNumber) {
  std::vector<Cell> flat = kCollapsed;
  flat[2].ids = {4, 5, 6, 7, 4, 5, 6, 7};
  const std::string path = write(flat, Encoding::Ascii);
  try {
    loadVtu(path, "");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cell 2 (hexahedron, ids 4 5 6 7 4 5 6 7) repeats a vertex id"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace umvr
