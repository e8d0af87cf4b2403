// Tests of the small scene-model pieces: mesh finalisation, topology, view, transfer
// function, memory accounting, options, synthetic meshes and Table 1 counts.
#include <gtest/gtest.h>

#include <cmath>
#include <memory_resource>
#include <stdexcept>

#include "cell_topology.h"
#include "error.h"
#include "mesh_info.h"
#include "memory.h"
#include "options.h"
#include "synthetic.h"
#include "transfer_function.h"
#include "use_set.h"
#include "view.h"

namespace umvr {
namespace {

Mesh oneTet(bool flipped) {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.scalars = {0, 1, 2, 3};
  m.cells = flipped ? std::vector<std::uint32_t>{0, 2, 1, 3} : std::vector<std::uint32_t>{0, 1, 2, 3};
  return m;
}

TEST(Mesh, FinalizeOrientsCellsPositively) {
  Mesh m = oneTet(true);
  finalizeMesh(m, "t");
  EXPECT_EQ(m.reorientedCells, 1u);
  EXPECT_GT(cellVolume(m, 0), 0);
  // Outward faces: each face's normal points away from the opposite vertex.
  Tri tris[12];
  cellTriangles(m, 0, tris);
  for (int f = 0; f < 4; ++f) {
    const Vec3 a = m.points[tris[f][0]], b = m.points[tris[f][1]], c = m.points[tris[f][2]];
    const Vec3 opposite = m.points[m.cell(0)[f]];
    EXPECT_LT(dot(cross(b - a, c - a), opposite - a), 0) << "face " << f;
  }
}

TEST(Mesh, FinalizeKeepsAndCountsZeroVolumeCells) {
  Mesh m = oneTet(false);
  m.points.push_back({0.5, 0.5, 0});
  m.scalars.push_back(0);
  m.cells.insert(m.cells.end(), {0, 1, 2, 4});  // flat: all four in z = 0
  finalizeMesh(m, "t");
  EXPECT_EQ(m.zeroVolumeCells, 1u);
  EXPECT_EQ(m.cellCount(), 2u);
}

TEST(Mesh, FinalizeRejectsBadInput) {
  Mesh m = oneTet(false);
  m.cells[2] = 9;
  EXPECT_THROW(finalizeMesh(m, "t"), InputError);
  m = oneTet(false);
  m.points[1].y = NAN;
  EXPECT_THROW(finalizeMesh(m, "t"), InputError);
  m = oneTet(false);
  m.scalars[0] = INFINITY;
  EXPECT_THROW(finalizeMesh(m, "t"), InputError);
  m = oneTet(false);
  m.cells.clear();
  EXPECT_THROW(finalizeMesh(m, "t"), InputError);
}

TEST(Topology, HexQuadSplitAgreesBetweenNeighbours) {
  // Every interior triangle of a hex grid is shared by exactly two cells.
  const Mesh m = makeShape("cube", 4, GridSplit::Hex);
  const MeshInfo info = computeMeshInfo(m);
  EXPECT_EQ(info.nonManifoldFaces, 0u);
  EXPECT_EQ(info.boundaryFaces, 6u * 4 * 4 * 2);
  EXPECT_EQ(info.faces, (3u * 4 * 4 * 5) * 2);  // 240 quads, each two triangles
}

TEST(Topology, TetSplitsAreConforming) {
  for (GridSplit s : {GridSplit::Tet5, GridSplit::Tet6}) {
    const Mesh m = makeShape("cube", 5, s);
    const MeshInfo info = computeMeshInfo(m);
    EXPECT_EQ(info.nonManifoldFaces, 0u);
    EXPECT_EQ(info.boundaryFaces, 6u * 5 * 5 * 2) << "split " << int(s);
    EXPECT_EQ(m.zeroVolumeCells, 0u);
    double volume = 0;
    for (std::size_t c = 0; c < m.cellCount(); ++c) volume += cellVolume(m, c);
    EXPECT_NEAR(volume, 1.0, 1e-12);
  }
}

TEST(Synthetic, ShapesHaveTheirTopology) {
  // Boundary faces of carved shapes: tunnel adds inner walls, cavity an inner closed surface.
  const MeshInfo cube = computeMeshInfo(makeShape("cube", 8, GridSplit::Hex));
  const MeshInfo tunnel = computeMeshInfo(makeShape("tunnel", 8, GridSplit::Hex));
  const MeshInfo cavity = computeMeshInfo(makeShape("cavity", 8, GridSplit::Hex));
  EXPECT_EQ(cavity.boundaryFaces, cube.boundaryFaces + 6u * 4 * 4 * 2);
  EXPECT_EQ(tunnel.boundaryFaces, cube.boundaryFaces - 2u * 4 * 4 * 2 + 4u * 4 * 8 * 2);
  EXPECT_THROW(makeShape("sphere", 4, GridSplit::Hex), InputError);
}

TEST(UseSet, NeighbourAcrossEveryInteriorFace) {
  const Mesh m = makeShape("tunnel", 4, GridSplit::Tet5);
  std::pmr::monotonic_buffer_resource pool;
  const UseSet use(m, &pool, &pool);
  const MeshInfo info = computeMeshInfo(m);
  std::uint64_t boundary = 0;
  for (std::uint32_t c = 0; c < m.cellCount(); ++c) {
    Tri tris[12];
    const int n = cellTriangles(m, c, tris);
    for (int t = 0; t < n; ++t) {
      const std::uint32_t nb = use.neighbour(m, c, tris[t]);
      if (nb == UseSet::kNoCell) {
        ++boundary;
        continue;
      }
      EXPECT_NE(nb, c);
      EXPECT_EQ(use.neighbour(m, nb, tris[t]), c);
    }
  }
  EXPECT_EQ(boundary, info.boundaryFaces);
}

TEST(View, PixelRaysFollowTheDesignFormula) {
  View v;
  v.dir = {0, 0, -1};
  v.up = {0, 1, 0};
  v.center = {1, 2, 3};
  v.width = 4;
  v.imageWidth = 8;
  v.imageHeight = 4;
  const Camera cam(v);
  // right = dir × up = (1,0,0); up' = right × dir = (0,1,0); height = 2.
  const Vec3 o = cam.rayOrigin(0, 0);
  EXPECT_NEAR(o.x, 1 + (0.5 / 8 - 0.5) * 4, 1e-15);
  EXPECT_NEAR(o.y, 2 + (0.5 - 0.5 / 4) * 2, 1e-15);
  const Vec3 q = cam.project(o);
  EXPECT_NEAR(q.x, 0.5, 1e-12);
  EXPECT_NEAR(q.y, 0.5, 1e-12);
  EXPECT_NEAR(cam.project(o + v.dir * 2.5).z - q.z, 2.5, 1e-12);
}

TEST(View, FitViewFramesTheMeshWithMargin) {
  const Mesh m = makeShape("cube", 2, GridSplit::Tet5);
  const View v = fitView(m, {0, 0, -1}, {0, 1, 0}, 100, 50);
  EXPECT_NEAR(v.width, 2.0 * 1.1, 1e-12);  // height-limited: 1 / (50/100), plus 5% a side
  EXPECT_NEAR(v.center.x, 0.5, 1e-12);
  EXPECT_THROW(fitView(m, {0, 0, 0}, {0, 1, 0}, 10, 10), InputError);
  EXPECT_THROW(fitView(m, {0, 1, 0}, {0, 1, 0}, 10, 10), InputError);
}

TEST(TransferFunction, ParsesAndInterpolates) {
  const auto tf = TransferFunction::parse("# comment\n0 0 0 0 0\n\n1 1 0.5 0 2  # trailing\n", "t.tf");
  const TfSample s = tf(0.25);
  EXPECT_DOUBLE_EQ(s.r, 0.25);
  EXPECT_DOUBLE_EQ(s.g, 0.125);
  EXPECT_DOUBLE_EQ(s.tau, 0.5);
  EXPECT_DOUBLE_EQ(tf(-5).tau, 0.0);  // clamped
  EXPECT_DOUBLE_EQ(tf(5).tau, 2.0);
  const auto r = tf.rescaled(10, 20);
  EXPECT_DOUBLE_EQ(r(15).tau, 1.0);
}

TEST(TransferFunction, RejectsBadFilesNamingTheLine) {
  auto message = [](const std::string& text) {
    try {
      TransferFunction::parse(text, "bad.tf");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("1 0 0 0 1\n0 0 0 0 1\n").rfind("bad.tf:2:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0 -1\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0 1 7\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("zero 0 0 0 1\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0 nan\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("# nothing\n").rfind("bad.tf:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0 1e400\n").rfind("bad.tf:1:", 0), 0u);
  EXPECT_EQ(message("0 0 0 0 1x\n").rfind("bad.tf:1:", 0), 0u);
}

// Issue 16: a number below the smallest double is read as 0 (or a denormal), as the mesh
// loaders read it, not refused.
TEST(TransferFunction, ReadsAnUnderflowAsZero) {
  const TransferFunction tf = TransferFunction::parse("0 1e-400 0 0 1\n1 1 1 1 1e-320\n", "tiny.tf");
  ASSERT_EQ(tf.points().size(), 2u);
  EXPECT_EQ(tf.points()[0].r, 0.0);
  EXPECT_GT(tf.points()[1].tau, 0.0);  // 1e-320 is a denormal, not 0
  EXPECT_LT(tf.points()[1].tau, 1e-300);
}

TEST(Memory, CountsPerStructureAndPeak) {
  CountingResource res;
  {
    std::pmr::vector<int> a(1000, 0, res.named("a"));
    {
      std::pmr::vector<double> b(500, 0.0, res.named("b"));
      EXPECT_EQ(res.currentBytes(), 1000 * sizeof(int) + 500 * sizeof(double));
    }
    EXPECT_EQ(res.find("b")->currentBytes(), 0u);
    EXPECT_EQ(res.find("b")->peakBytes(), 500 * sizeof(double));
    EXPECT_EQ(res.find("a")->currentBytes(), 1000 * sizeof(int));
  }
  EXPECT_EQ(res.currentBytes(), 0u);
  EXPECT_EQ(res.peakBytes(), 1000 * sizeof(int) + 500 * sizeof(double));
  EXPECT_EQ(res.named("a"), res.named("a"));
}

// A statistics-only structure is counted apart: never in the algorithm's current or peak.
TEST(Memory, StatisticsAreCountedApart) {
  CountingResource res;
  {
    std::pmr::vector<int> a(1000, 0, res.named("a"));
    std::pmr::vector<std::uint16_t> counts(300, 0, res.statistics("counts"));
    EXPECT_EQ(res.currentBytes(), 1000 * sizeof(int));
    EXPECT_EQ(res.statisticsCurrentBytes(), 300 * sizeof(std::uint16_t));
    EXPECT_EQ(res.find("counts")->account(), Account::Statistics);
    EXPECT_EQ(res.find("a")->account(), Account::Algorithm);
  }
  EXPECT_EQ(res.peakBytes(), 1000 * sizeof(int));
  EXPECT_EQ(res.statisticsPeakBytes(), 300 * sizeof(std::uint16_t));
  EXPECT_EQ(res.statisticsCurrentBytes(), 0u);
  EXPECT_THROW(res.named("counts"), std::logic_error);  // one structure, one account

  MemoryReport report;
  report.entries = {{"a", Lifetime::Persistent, 40, 40},
                    {"counts", Lifetime::PerFrame, 6, 6, Account::Statistics}};
  EXPECT_EQ(report.currentBytes(), 40u);
  EXPECT_EQ(report.persistentBytes(), 40u);
  EXPECT_EQ(report.statisticsCurrentBytes(), 6u);
}

TEST(Options, UnknownAndUnusedOptionsAreErrors) {
  Options o = Options::parse({"precision=float", "neighbours=1"});
  EXPECT_EQ(o.take("precision", "double", {"float", "double"}), "float");
  EXPECT_THROW(o.requireAllUsed("vfray"), InputError);
  EXPECT_TRUE(o.takeBool("neighbours", false));
  EXPECT_NO_THROW(o.requireAllUsed("vfray"));
  EXPECT_THROW(Options::parse({"novalue"}), InputError);
  EXPECT_THROW(Options::parse({"a=1", "a=2"}), InputError);
  Options p = Options::parse({"precision=half"});
  EXPECT_THROW(p.take("precision", "double", {"float", "double"}), InputError);
}

TEST(Options, EveryTakeIsDeclaredOnceWithItsDefault) {
  Options o;
  o.take("precision", "double", {"double", "float"});
  o.takeBool("neighbours", false);
  o.takeInt("block", 4096, 1, 65536);
  o.take("precision", "double", {"double", "float"});
  ASSERT_EQ(o.declared().size(), 3u);
  EXPECT_EQ(o.declared()[0].key, "precision");
  EXPECT_EQ(o.declared()[0].fallback, "double");
  EXPECT_EQ(o.declared()[0].accepted, "double|float");
  EXPECT_EQ(o.declared()[1].accepted, "0|1");
  EXPECT_EQ(o.declared()[1].fallback, "0");
  EXPECT_EQ(o.declared()[2].accepted, "1..65536");
  EXPECT_EQ(o.declared()[2].fallback, "4096");
}

}  // namespace
}  // namespace umvr
