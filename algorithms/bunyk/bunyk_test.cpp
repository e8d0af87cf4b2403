// Bunyk against the reference on the hard scenes (measured, not required to agree in float),
// double precision on the non-degenerate ones (required to agree), its face list, memory
// accounting and options.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "../common/cell_topology.h"
#include "../common/error.h"
#include "../common/predicates.h"
#include "../common/registry.h"
#include "../common/synthetic.h"
#include "../reference/compare.h"
#include "bunyk.h"
#include "bunyk_topology.h"
#include "bunyk_walk.h"

namespace umvr {
namespace {

// Faces sharing an edge must see one value for it whichever way they walk it (else a pixel
// centre on the edge is inside one and outside the other by rounding): the edge function on
// vertices relative to the pixel centre is exactly antisymmetric. Where it is clear of its
// rounding error it also has the exact orientation's sign.
TEST(Bunyk, EdgeFunctionIsAntisymmetricAndHasTheOrientationsSign) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(0.0f, 512.0f);
  std::uniform_int_distribution<int> lattice(0, 511);
  int checkedSigns = 0;
  for (int n = 0; n < 200000; ++n) {
    // Every fourth point on pixel centres and every fourth on the lattice, where ties live.
    auto point = [&](int kind) {
      if (kind == 0) return ViewPoint<float>{float(lattice(rng)) + 0.5f, float(lattice(rng)) + 0.5f, 0.0f};
      if (kind == 1) return ViewPoint<float>{float(lattice(rng)), float(lattice(rng)), 0.0f};
      return ViewPoint<float>{coord(rng), coord(rng), 0.0f};
    };
    const ViewPoint<float> a = point(n % 4), b = point((n / 4) % 4);
    const float pu = float(lattice(rng)) + 0.5f, pv = float(lattice(rng)) + 0.5f;
    const BunykRel<float> ra = bunykRelative(a, pu, pv), rb = bunykRelative(b, pu, pv);
    const float ab = bunykEdge(ra, rb), ba = bunykEdge(rb, ra);
    ASSERT_EQ(ab, -ba) << a.u << " " << a.v << " " << b.u << " " << b.v << " at " << pu << " " << pv;
    const float bound = 4 * std::numeric_limits<float>::epsilon() * (std::abs(ra.u * rb.v) + std::abs(ra.v * rb.u));
    if (std::abs(ab) > bound) {
      const int exact = orient2dExact({a.u, a.v}, {b.u, b.v}, {pu, pv});
      ASSERT_EQ(ab > 0 ? 1 : -1, exact) << a.u << " " << a.v << " " << b.u << " " << b.v << " at " << pu << " " << pv;
      ++checkedSigns;
    }
  }
  EXPECT_GT(checkedSigns, 100000);  // the sign check ran on most samples
}

// The exit test reads each tet face as two edges and one negated without forming the
// negation: it must answer exactly as the closed test on the negated value, for signed
// zeros, infinities and NaN too.
TEST(Bunyk, FlippedInsideTestIsTheInsideTestOfTheNegatedEdge) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float values[] = {-inf, -1.0f, -1e-30f, -0.0f, 0.0f, 1e-30f, 2.0f, inf, nan};
  for (float x : values)
    for (float y : values)
      for (float z : values) EXPECT_EQ(bunykInsideFlipped(x, y, z), bunykInside(x, y, -z)) << x << " " << y << " " << z;
}

std::unique_ptr<Renderer> bunyk(const std::string& precision, const std::string& exit = "progress") {
  Options o;
  o.set("precision", precision);
  o.set("exit", exit);
  return createRenderer("bunyk", o);
}

TEST(Bunyk, HardScenesTable) {
  std::ostringstream table;
  table << "| scene | degenerate view | precision | exit rule | wrong pixels (> 1e-3) | max abs diff | unresolved | degenerate events |\n"
        << "|---|---|---|---|---|---|---|---|\n";
  for (const HardScene& scene : hardScenes(33)) {
    for (const auto& [precision, exit] : std::vector<std::pair<std::string, std::string>>{
             {"float", "progress"}, {"double", "progress"}, {"float", "nearest"}, {"double", "nearest"}}) {
      CountingResource memory;
      auto renderer = bunyk(precision, exit);
      const Agreement a = compareWithReference(*renderer, memory, scene, IntegratorKind::Exact);
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %zu | %.3g | %llu | %llu |\n", scene.name.c_str(),
                    scene.degenerateView ? "yes" : "no", precision.c_str(), exit.c_str(), a.wrongPixels, a.maxAbsDiff,
                    (unsigned long long)a.stats.unresolvedPixels, (unsigned long long)a.stats.degenerateEvents);
      table << line;
      EXPECT_EQ(a.stats.nanPixels, 0u) << scene.name << " " << precision;
      EXPECT_GT(a.stats.rays, 0u) << scene.name;
      // The default rule in double must match the reference where the view is not degenerate.
      if (precision == "double" && exit == "progress" && !scene.degenerateView) {
        EXPECT_LE(a.maxAbsDiff, 1e-6) << scene.name;
        EXPECT_EQ(a.stats.unresolvedPixels, 0u) << scene.name;
      }
    }
  }
  std::cout << table.str();
  std::ofstream("bunyk_hard_scenes.md") << table.str();  // in the test's build directory
}

TEST(Bunyk, FaceListMatchesIndependentCount) {
  for (GridSplit split : {GridSplit::Tet5, GridSplit::Tet6, GridSplit::Hex}) {
    const Mesh mesh = makeShape("cavity", 6, split);
    std::map<Tri, int> uses;
    Tri tris[12];
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
      const int n = cellTriangles(mesh, c, tris);
      for (int t = 0; t < n; ++t) ++uses[sortedTri(tris[t])];
    }
    std::size_t boundary = 0;
    for (const auto& [t, n] : uses) boundary += n == 1;
    CountingResource memory;
    BunykTopology<float> topo(memory);
    topo.build(mesh);
    ASSERT_EQ(topo.faces.size(), uses.size());
    ASSERT_EQ(topo.records.size(), uses.size());
    EXPECT_EQ(topo.boundaryFaces, boundary);
    EXPECT_EQ(topo.nonManifoldTriangles, 0u);
    // Each cell's faces are its triangles; each face is in the referredBy list of its vertices.
    const int perCell = trianglesPerCell(mesh.cellType);
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
      const int n = cellTriangles(mesh, c, tris);
      for (int t = 0; t < n; ++t) {
        const std::uint32_t face = topo.cellFaces[c * perCell + t];
        const BunykFace& f = topo.faces[face];
        const BunykFaceCells& cells = topo.records[face].cells;
        const Tri s = sortedTri(tris[t]);
        EXPECT_TRUE(f.v[0] == s[0] && f.v[1] == s[1] && f.v[2] == s[2]);
        EXPECT_TRUE(cells.cell[0] == c || cells.cell[1] == c);
      }
    }
    std::size_t listed = 0;
    for (std::size_t v = 0; v + 1 < topo.referredByOffsets.size(); ++v)
      for (std::uint32_t k = topo.referredByOffsets[v]; k < topo.referredByOffsets[v + 1]; ++k) {
        const BunykFace& f = topo.faces[topo.referredByFaces[k]];
        EXPECT_TRUE(f.v[0] == v || f.v[1] == v || f.v[2] == v);
        ++listed;
      }
    EXPECT_EQ(listed, 3 * uses.size());
  }
}

// prepare sizes every persistent structure exactly (a counting pass first): its peak is what
// it keeps, not an upper-bound layout shrunk afterwards.
TEST(Bunyk, PrepareHoldsNoMoreThanItKeeps) {
  for (GridSplit split : {GridSplit::Tet5, GridSplit::Hex}) {
    const Mesh mesh = makeShape("cavity", 6, split);
    CountingResource memory;
    auto renderer = createRenderer("bunyk", Options{});
    renderer->prepare(mesh, memory);
    EXPECT_EQ(memory.peakBytes(), memory.currentBytes());
    EXPECT_EQ(renderer->memory().peakTotalBytes, memory.currentBytes());
    EXPECT_GT(memory.find("faceBuildScratch")->peakBytes(), 0u);
    EXPECT_EQ(memory.find("faceBuildScratch")->currentBytes(), 0u);
  }
}

TEST(Bunyk, MemoryMatchesCountingResource) {
  for (const std::string precision : {"float", "double"}) {
    const auto scenes = hardScenes(33);
    const HardScene& scene = scenes.front();
    CountingResource memory;
    auto renderer = bunyk(precision);
    renderer->prepare(scene.mesh, memory);
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    // Two frames of different sizes: the per-frame structures must grow without being lost.
    for (int size : {17, 33}) {
      View view = scene.view;
      view.imageWidth = view.imageHeight = size;
      Image image(size, size);
      FrameStats stats;
      renderer->render(view, integrator, image, stats);
    }
    const MemoryReport report = renderer->memory();
    ASSERT_EQ(report.entries.size(), 9u);
    for (const MemoryEntry& e : report.entries) {
      const auto* counted = memory.find(e.name);
      ASSERT_NE(counted, nullptr) << e.name;
      // The counting pass's scratch is freed before prepare returns.
      if (e.name != "faceBuildScratch") {
        EXPECT_GT(e.currentBytes, 0u) << e.name;
      }
      EXPECT_NEAR(double(e.currentBytes), double(counted->currentBytes()), 0.01 * counted->currentBytes()) << e.name;
      EXPECT_NEAR(double(e.peakBytes), double(counted->peakBytes()), 0.01 * counted->peakBytes()) << e.name;
    }
    EXPECT_NEAR(double(report.currentBytes()), double(memory.currentBytes()), 0.01 * memory.currentBytes());
    EXPECT_NEAR(double(report.peakTotalBytes), double(memory.peakBytes()), 0.01 * memory.peakBytes());
  }
}

TEST(Bunyk, RejectsUnknownOptions) {
  Options unknown;
  unknown.set("neighbours", "1");
  EXPECT_THROW(createRenderer("bunyk", unknown), InputError);
  Options badPrecision;
  badPrecision.set("precision", "half");
  EXPECT_THROW(createRenderer("bunyk", badPrecision), InputError);
  Options badExit;
  badExit.set("exit", "farthest");
  EXPECT_THROW(createRenderer("bunyk", badExit), InputError);
  EXPECT_NO_THROW(bunyk("double"));
}

}  // namespace
}  // namespace umvr
