// ME-Ray against the reference on every hard scene, its face store, its memory accounting and
// its options.
#include "meray.h"

#include <gtest/gtest.h>

#include <set>

#include "../common/cell_topology.h"
#include "../common/error.h"
#include "../common/registry.h"
#include "../reference/compare.h"
#include "memory_check.h"

namespace umvr {
namespace {

std::unique_ptr<Renderer> meRay() {
  Options none;
  return makeMeRay(none);
}

std::size_t distinctTriangles(const Mesh& mesh) {
  std::set<Tri> faces;
  Tri tris[12];
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const int n = cellTriangles(mesh, c, tris);
    for (int k = 0; k < n; ++k) faces.insert(sortedTri(tris[k]));
  }
  return faces.size();
}

TEST(MeRay, AgreesWithReferenceOnHardScenes) {
  for (const HardScene& scene : hardScenes(33)) {
    CountingResource memory;
    auto renderer = meRay();
    const Agreement a = compareWithReference(*renderer, memory, scene);
    EXPECT_LE(a.maxAbsDiff, 1e-6) << scene.name << ": " << a.pixelsOver1e6 << " pixels over 1e-6";
    EXPECT_EQ(a.stats.unresolvedPixels, 0u) << scene.name;
    EXPECT_EQ(a.stats.nanPixels, 0u) << scene.name;
    EXPECT_GT(a.stats.cellSteps, 0u) << scene.name;
    EXPECT_GE(a.stats.cellSteps, a.stats.rays) << scene.name;
    if (scene.degenerateView) {
      EXPECT_GT(a.stats.degenerateEvents, 0u) << scene.name;
    }
    EXPECT_EQ(memoryMismatch(renderer->memory(), memory), "") << scene.name;
  }
}

// One hex whose top quad is folded into a valley along its split diagonal (vertices 4 and 6
// lowered), seen across the valley from below its rim: rays enter the cell, leave it through
// one slope, cross the valley and enter it again, so the walk meets a cell with two back hits
// and must take the nearer one.
HardScene valleyHex() {
  HardScene s;
  s.name = "valley-hex";
  Mesh& m = s.mesh;
  m.cellType = CellType::Hex;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0.3}, {1, 0, 1}, {1, 1, 0.3}, {0, 1, 1}};
  m.scalars = {0, 1, 2, 3, 4, 5, 6, 7};
  m.cells = {0, 1, 2, 3, 4, 5, 6, 7};
  finalizeMesh(m, "valley-hex");
  s.view = fitView(m, {-1, 1, 0.12}, {0, 0, 1}, 41, 41);
  s.tf = TransferFunction::preset("default", 0, 7, 0.5);
  return s;
}

TEST(MeRay, NonConvexHexTakesTheNearerBackHit) {
  const HardScene scene = valleyHex();
  CountingResource memory;
  auto renderer = meRay();
  const Agreement a = compareWithReference(*renderer, memory, scene);
  EXPECT_LE(a.maxAbsDiff, 1e-6) << a.pixelsOver1e6 << " pixels over 1e-6";
  EXPECT_EQ(a.stats.unresolvedPixels, 0u);
  // Some rays re-enter the cell: more entries than rays, and more steps than rays.
  EXPECT_GT(a.stats.extra.at("entries"), double(a.stats.rays));
  EXPECT_EQ(a.stats.extra.at("maxEntriesPerPixel"), 2.0);
}

TEST(MeRay, CreatesEachFaceAtMostOncePerFrame) {
  for (const HardScene& scene : hardScenes(33)) {
    CountingResource memory;
    auto renderer = meRay();
    const Agreement a = compareWithReference(*renderer, memory, scene);
    const FrameStats& s = a.stats;
    ASSERT_EQ(s.faceCreationHistogram.size(), 2u) << scene.name;
    EXPECT_EQ(s.faceCreationHistogram[1], s.facesCreated) << scene.name;
    EXPECT_EQ(double(s.facesCreated), s.extra.at("faceStoreSize")) << scene.name;
    EXPECT_LE(s.facesCreated, distinctTriangles(scene.mesh)) << scene.name;
    // Every step reads its exit face, so the store is filled by the walk, not only by entries.
    EXPECT_GT(s.facesCreated, std::uint64_t(s.extra.at("maxEntriesPerPixel"))) << scene.name;
  }
}

// store=shared: one face store for every thread, claimed by compare-and-swap. The image is
// the per-thread stores' bit for bit, the store holds one copy of the slots, and each face is
// created once (twice at most where two threads reach its two sides at once).
TEST(MeRay, SharedStoreGivesTheSameImageWithOneCopyOfTheSlots) {
  for (const HardScene& scene : hardScenes(45)) {
    const Integrator integrator(IntegratorKind::Psi1024, scene.tf);
    auto frame = [&](const char* store, int threads, std::uint64_t& slotBytes, FrameStats& stats) {
      Options options = Options::parse({std::string("store=") + store});
      CountingResource memory;
      auto r = makeMeRay(options);
      r->setThreads(threads);
      r->prepare(scene.mesh, memory);
      Image image(scene.view.imageWidth, scene.view.imageHeight);
      r->render(scene.view, integrator, image, stats);
      for (const MemoryEntry& e : r->memory().entries)
        if (e.name == "faceSlots") slotBytes = e.currentBytes;
      return image;
    };
    std::uint64_t oneSlots = 0, sharedSlots = 0, threadSlots = 0;
    FrameStats oneStats, sharedStats, threadStats;
    const Image one = frame("thread", 1, oneSlots, oneStats);
    const Image shared = frame("shared", 3, sharedSlots, sharedStats);
    const Image perThread = frame("thread", 3, threadSlots, threadStats);
    EXPECT_EQ(shared.data(), one.data()) << scene.name;
    EXPECT_EQ(perThread.data(), one.data()) << scene.name;
    EXPECT_EQ(sharedStats.threads, 3) << scene.name;
    EXPECT_EQ(sharedSlots, oneSlots) << scene.name << ": the shared store has one copy of faceSlots";
    EXPECT_EQ(threadSlots, 3 * oneSlots) << scene.name << ": one copy per thread";
    EXPECT_LE(sharedStats.facesCreated, 2 * oneStats.facesCreated) << scene.name;
    EXPECT_LE(sharedStats.facesCreated, threadStats.facesCreated) << scene.name;
  }
}

TEST(MeRay, SecondFrameReusesStructuresAndStillAgrees) {
  const auto scenes = hardScenes(33);
  const HardScene& scene = scenes[6];  // tunnel-oblique: leaves and re-enters the mesh
  CountingResource memory;
  auto renderer = meRay();
  const Agreement first = compareWithReference(*renderer, memory, scene);
  // A larger frame of another view: every per-frame structure grows.
  HardScene bigger = scene;
  bigger.view = fitView(scene.mesh, {0.2, -0.9, -0.4}, {0, 0, 1}, 47, 41);
  const Integrator integrator(IntegratorKind::Exact, scene.tf);
  Image image(47, 41);
  FrameStats stats;
  renderer->render(bigger.view, integrator, image, stats);
  EXPECT_EQ(stats.unresolvedPixels, 0u);
  EXPECT_EQ(memoryMismatch(renderer->memory(), memory), "");
  // Back to the first view: the same image as the first frame, bit for bit.
  Image again(33, 33);
  FrameStats againStats;
  renderer->render(scene.view, integrator, again, againStats);
  EXPECT_EQ(maxAbsDifference(again, first.image), 0.0);
  EXPECT_EQ(againStats.facesCreated, first.stats.facesCreated);
  EXPECT_EQ(memoryMismatch(renderer->memory(), memory), "");
}

TEST(MeRay, ReportsEveryStructureWithItsLifetime) {
  const auto scenes = hardScenes(33);
  CountingResource memory;
  auto renderer = meRay();
  compareWithReference(*renderer, memory, scenes[0]);
  const MemoryReport r = renderer->memory();
  for (const char* name : {"useSetOffsets", "useSetCells", "neighbours"}) {
    ASSERT_NE(r.find(name), nullptr) << name;
    EXPECT_EQ(r.find(name)->lifetime, Lifetime::Persistent) << name;
    EXPECT_GT(r.find(name)->currentBytes, 0u) << name;
  }
  for (const char* name : {"viewVertices", "pixelEntryOffsets", "pixelEntries", "faceSlots", "faceStore"}) {
    ASSERT_NE(r.find(name), nullptr) << name;
    EXPECT_EQ(r.find(name)->lifetime, Lifetime::PerFrame) << name;
    EXPECT_GT(r.find(name)->currentBytes, 0u) << name;
  }
  const Mesh& mesh = scenes[0].mesh;
  EXPECT_EQ(r.find("neighbours")->currentBytes, mesh.cellCount() * 4 * sizeof(std::uint32_t));
  EXPECT_EQ(r.find("faceSlots")->currentBytes, mesh.cellCount() * 4 * sizeof(std::uint32_t));
}

TEST(MeRay, RejectsUnknownOption) {
  EXPECT_THROW(createRenderer("meray", Options::parse({"precision=float"})), InputError);
  EXPECT_THROW(createRenderer("meray", Options::parse({"nosuchoption=1"})), InputError);
  EXPECT_NO_THROW(createRenderer("meray", Options()));
  EXPECT_THROW(createRenderer("meray", Options::parse({"store=both"})), InputError);
}

}  // namespace
}  // namespace umvr
