// Properties every registered algorithm must have, checked through the registry so that a
// new algorithm is covered the moment it is registered.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/error.h"
#include "common/hard_scenes.h"
#include "common/registry.h"
#include "common/synthetic.h"
#include "reference/compare.h"
#include "reference_agreement.h"

namespace umvr {
namespace {

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, RejectsAnUnknownOption) {
  EXPECT_THROW(createRenderer(GetParam(), Options::parse({"no-such-option=1"})), InputError);
}

// The options `umvr render --help` lists are the ones the algorithm takes: each listed value
// is accepted, and a value outside a listed set is rejected.
TEST_P(EveryAlgorithm, ListedOptionsAreAccepted) {
  Options none;
  findAlgorithm(GetParam())->create(none);
  for (const Options::Declared& d : none.declared()) {
    EXPECT_NO_THROW(createRenderer(GetParam(), Options::parse({d.key + "=" + d.fallback}))) << d.key;
    if (d.accepted.find('|') == std::string::npos) continue;
    std::size_t start = 0;
    while (start <= d.accepted.size()) {
      const std::size_t bar = std::min(d.accepted.find('|', start), d.accepted.size());
      const std::string value = d.accepted.substr(start, bar - start);
      EXPECT_NO_THROW(createRenderer(GetParam(), Options::parse({d.key + "=" + value}))) << d.key << "=" << value;
      start = bar + 1;
    }
    EXPECT_THROW(createRenderer(GetParam(), Options::parse({d.key + "=not-a-listed-value"})), InputError) << d.key;
  }
  const std::string summary = optionSummary(*findAlgorithm(GetParam()));
  for (const Options::Declared& d : none.declared())
    EXPECT_NE(summary.find(d.key + "=" + d.accepted), std::string::npos) << summary;
}

// memory() is computed by the algorithm from its own containers; the CountingResource saw
// every allocation. They must agree (ARCHITECTURE.md §5), after prepare and after a frame.
TEST_P(EveryAlgorithm, MemoryReportAgreesWithTheCountingResource) {
  const Mesh mesh = makeShape("tunnel", 6, GridSplit::Tet5);
  const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 48, 48);
  CountingResource memory;
  auto r = createRenderer(GetParam(), Options{});
  r->prepare(mesh, memory);
  EXPECT_NEAR(double(r->memory().currentBytes()), double(memory.currentBytes()), 0.01 * memory.currentBytes() + 64)
      << "after prepare";
  Image image(48, 48);
  FrameStats stats;
  r->render(view, Integrator(IntegratorKind::Psi1024, TransferFunction::preset("default", 0, 1, 2)), image, stats);
  const MemoryReport report = r->memory();
  EXPECT_NEAR(double(report.currentBytes()), double(memory.currentBytes()), 0.01 * memory.currentBytes() + 64)
      << "after a frame";
  EXPECT_LE(double(report.peakTotalBytes), 1.01 * memory.peakBytes() + 64);
  EXPECT_GE(double(report.peakTotalBytes), 0.99 * memory.peakBytes() - 64);
  // Statistics-only structures are reported apart, in the account they were allocated in.
  EXPECT_EQ(report.statisticsCurrentBytes(), memory.statisticsCurrentBytes());
  EXPECT_EQ(report.statisticsPeakBytes, memory.statisticsPeakBytes());
  for (const auto* named : memory.structures()) {
    if (const MemoryEntry* e = report.find(named->name())) {
      EXPECT_EQ(e->account, named->account()) << named->name();
    }
  }
  EXPECT_GT(stats.rays, 0u);
  EXPECT_EQ(image.nanPixels(), 0u);
}

// Two frames of different views from one prepare give the same images as fresh renderers:
// nothing of one frame leaks into the next.
TEST_P(EveryAlgorithm, FramesAreIndependent) {
  const Mesh mesh = makeShape("cavity", 5, GridSplit::Tet6);
  const Integrator integ(IntegratorKind::Exact, TransferFunction::preset("default", 0, 1, 2));
  const View a = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 32, 32);
  const View b = fitView(mesh, {0.5, -0.2, -0.7}, {0, 1, 0}, 40, 24);
  CountingResource memory;
  auto r = createRenderer(GetParam(), Options{});
  r->prepare(mesh, memory);
  Image a1(32, 32), b1(40, 24), a2(32, 32);
  FrameStats s;
  r->render(a, integ, a1, s);
  r->render(b, integ, b1, s);
  r->render(a, integ, a2, s);
  EXPECT_EQ(maxAbsDifference(a1, a2), 0.0);
  CountingResource fresh;
  auto r2 = createRenderer(GetParam(), Options{});
  r2->prepare(mesh, fresh);
  Image b2(40, 24);
  r2->render(b, integ, b2, s);
  EXPECT_EQ(maxAbsDifference(b1, b2), 0.0);
}

// The robust algorithms agree with the reference on the whole hard-scene list; the others
// must at least finish without NaN.
TEST_P(EveryAlgorithm, HardScenes) {
  const std::string key = GetParam();
  if (key == "reference") GTEST_SKIP() << "the reference is the oracle";
  auto probe = createRenderer(key, Options{});
  const Capabilities caps = probe->capabilities();
  for (const HardScene& scene : hardScenes(21))
    if (scene.mesh.cellType != CellType::Hex || caps.hexes) checkAgainstReference(key, Options{}, scene);
}

// --threads N splits the frame (rows or screen tiles that own their pixels) without changing
// one bit of the image, on every hard scene; the stats say how many threads really ran, and
// the memory report still agrees with the CountingResource (per-thread structures included).
TEST_P(EveryAlgorithm, ImageIsTheSameForEveryThreadCount) {
  const std::string key = GetParam();
  for (const HardScene& scene : hardScenes(21)) {
    if (scene.mesh.cellType == CellType::Hex && !createRenderer(key, Options{})->capabilities().hexes) continue;
    const Integrator integrator(IntegratorKind::Psi1024, scene.tf);
    Image one(scene.view.imageWidth, scene.view.imageHeight);
    for (const int threads : {1, 2, 3}) {
      CountingResource memory;
      auto r = createRenderer(key, Options{});
      r->setThreads(threads);
      r->prepare(scene.mesh, memory);
      Image image(scene.view.imageWidth, scene.view.imageHeight);
      FrameStats stats;
      r->render(scene.view, integrator, image, stats);
      EXPECT_EQ(stats.threads, threads) << key << " on " << scene.name;
      if (threads == 1) {
        one = image;
        continue;
      }
      ASSERT_EQ(image.data().size(), one.data().size());
      EXPECT_EQ(std::memcmp(image.data().data(), one.data().data(), image.data().size() * sizeof(float)), 0) << key << " on " << scene.name << " with " << threads << " threads";
      const MemoryReport report = r->memory();
      EXPECT_NEAR(double(report.currentBytes()), double(memory.currentBytes()), 0.01 * memory.currentBytes() + 64)
          << key << " on " << scene.name << " with " << threads << " threads";
      EXPECT_GE(double(report.peakTotalBytes), 0.99 * memory.peakBytes() - 64) << key << " on " << scene.name;
    }
  }
}

// The double-precision ray casters make the same exact, perturbed decisions, so they cross the
// same cells, and each walks every (pixel, entry) once: VF-Ray's re-entered pixels, ME-Ray's
// and EME-Ray's entry lists take no second walk. A cell step more is work one of them
// repeats (VF-Ray's earlier re-entry handling walked such pixels twice).
TEST(RayCasters, WalkTheSameCellsOnceOnEveryHardScene) {
  for (const HardScene& scene : hardScenes(33)) {
    const Integrator integrator(IntegratorKind::Psi1024, scene.tf);
    std::uint64_t steps[3] = {};
    const char* casters[3] = {"vfray", "meray", "emeray"};
    for (int k = 0; k < 3; ++k) {
      CountingResource memory;
      auto r = createRenderer(casters[k], Options{});
      r->prepare(scene.mesh, memory);
      Image image(scene.view.imageWidth, scene.view.imageHeight);
      FrameStats stats;
      r->render(scene.view, integrator, image, stats);
      steps[k] = stats.cellSteps;
    }
    EXPECT_GT(steps[0], 0u) << scene.name;
    EXPECT_EQ(steps[0], steps[1]) << scene.name << ": VF-Ray against ME-Ray";
    EXPECT_EQ(steps[1], steps[2]) << scene.name << ": ME-Ray against EME-Ray";
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryAlgorithm, ::testing::ValuesIn(algorithmKeys()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace umvr
