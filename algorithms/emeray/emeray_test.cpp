// EME-Ray against the reference on every hard scene, and against ME-Ray: the same traversal
// with another face store must give the same image bit for bit.
#include "emeray.h"

#include <gtest/gtest.h>

#include "../common/error.h"
#include "../common/registry.h"
#include "../common/hard_scenes.h"
#include "../meray/memory_check.h"
#include "../meray/meray.h"
#include "../reference/compare.h"

namespace umvr {
namespace {

TEST(EmeRay, AgreesWithReferenceOnHardScenes) {
  for (const HardScene& scene : hardScenes(33)) {
    CountingResource memory;
    Options none;
    auto renderer = makeEmeRay(none);
    const Agreement a = compareWithReference(*renderer, memory, scene);
    EXPECT_LE(a.maxAbsDiff, 1e-6) << scene.name << ": " << a.pixelsOver1e6 << " pixels over 1e-6";
    EXPECT_EQ(a.stats.unresolvedPixels, 0u) << scene.name;
    EXPECT_EQ(a.stats.nanPixels, 0u) << scene.name;
    EXPECT_GT(a.stats.cellSteps, 0u) << scene.name;
    EXPECT_EQ(memoryMismatch(renderer->memory(), memory), "") << scene.name;
    // No face store: nothing per face is held.
    EXPECT_EQ(renderer->memory().find("faceStore"), nullptr);
    EXPECT_EQ(memory.find("faceStore"), nullptr);
  }
}

TEST(EmeRay, SameImageAsMeRayAndMoreFaceComputations) {
  for (const HardScene& scene : hardScenes(33)) {
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    const int w = scene.view.imageWidth, h = scene.view.imageHeight;
    CountingResource meMemory, emeMemory;
    Options none1, none2;
    auto me = makeMeRay(none1);
    auto eme = makeEmeRay(none2);
    me->prepare(scene.mesh, meMemory);
    eme->prepare(scene.mesh, emeMemory);
    Image meImage(w, h), emeImage(w, h);
    FrameStats meStats, emeStats;
    me->render(scene.view, integrator, meImage, meStats);
    eme->render(scene.view, integrator, emeImage, emeStats);
    EXPECT_EQ(maxAbsDifference(meImage, emeImage), 0.0) << scene.name;
    EXPECT_EQ(meStats.cellSteps, emeStats.cellSteps) << scene.name;
    EXPECT_EQ(meStats.segments, emeStats.segments) << scene.name;
    EXPECT_EQ(meStats.extra.at("entries"), emeStats.extra.at("entries")) << scene.name;
    // Each ME-Ray face is created once; EME-Ray computes it on every use, at least once.
    EXPECT_GT(emeStats.facesCreated, meStats.facesCreated) << scene.name;
    // The memory difference is exactly ME-Ray's face store.
    const std::uint64_t storeBytes = me->memory().find("faceSlots")->currentBytes + me->memory().find("faceStore")->currentBytes;
    EXPECT_EQ(me->memory().currentBytes(), eme->memory().currentBytes() + storeBytes) << scene.name;
  }
}

TEST(EmeRay, HistogramCountsEveryComputation) {
  const auto scenes = hardScenes(33);
  for (const HardScene& scene : {scenes[0], scenes[12]}) {  // a tet and a hex scene
    CountingResource memory;
    Options options;
    auto renderer = makeEmeRay(options);
    renderer->setStatistics(true);
    const Agreement a = compareWithReference(*renderer, memory, scene);
    std::uint64_t computations = 0, faces = 0;
    for (std::size_t k = 0; k < a.stats.faceCreationHistogram.size(); ++k) {
      computations += k * a.stats.faceCreationHistogram[k];
      faces += a.stats.faceCreationHistogram[k];
    }
    EXPECT_EQ(computations, a.stats.facesCreated) << scene.name;
    EXPECT_GT(a.stats.facesCreated, faces) << scene.name;  // faces are recomputed
    // The faces computed at least once are the faces ME-Ray puts in its store.
    CountingResource meMemory;
    Options none;
    auto me = makeMeRay(none);
    const Agreement m = compareWithReference(*me, meMemory, scene);
    EXPECT_EQ(faces, m.stats.facesCreated) << scene.name;
    EXPECT_LE(a.maxAbsDiff, 1e-6) << scene.name;
    EXPECT_EQ(memoryMismatch(renderer->memory(), memory), "") << scene.name;
    ASSERT_NE(renderer->memory().find("statsFaceCounts"), nullptr);
  }
}

// A frame without statistics (every timed frame) counts no histogram and holds no counters,
// with the same image and work as a statistics frame; a statistics frame's counters are on the
// statistics account, never in the peak heap.
TEST(EmeRay, HistogramOnlyInStatisticsFrames) {
  const HardScene scene = hardScenes(24)[0];
  CountingResource memory;  // outlives the renderer, which frees into it
  Options options;
  auto renderer = makeEmeRay(options);
  ASSERT_TRUE(renderer->hasStatistics());
  renderer->prepare(scene.mesh, memory);
  const Integrator integrator(IntegratorKind::Psi1024, scene.tf);
  auto frame = [&](bool statistics, FrameStats& stats) {
    renderer->setStatistics(statistics);
    Image image(scene.view.imageWidth, scene.view.imageHeight);
    renderer->render(scene.view, integrator, image, stats);
    return image;
  };
  FrameStats plain, counted, plainAgain;
  const Image a = frame(false, plain);
  const std::uint64_t plainPeak = renderer->memory().peakTotalBytes;
  const Image b = frame(true, counted);
  const Image c = frame(false, plainAgain);
  EXPECT_TRUE(plain.faceCreationHistogram.empty());
  EXPECT_TRUE(plainAgain.faceCreationHistogram.empty());
  ASSERT_FALSE(counted.faceCreationHistogram.empty());
  EXPECT_EQ(plain.facesCreated, counted.facesCreated);
  EXPECT_EQ(plain.cellSteps, counted.cellSteps);
  EXPECT_EQ(maxAbsDifference(a, b), 0.0);
  EXPECT_EQ(maxAbsDifference(a, c), 0.0);
  EXPECT_EQ(renderer->memory().peakTotalBytes, plainPeak);  // the counters are not the algorithm's
  EXPECT_GT(renderer->memory().statisticsPeakBytes, 0u);
  EXPECT_EQ(memory.statisticsCurrentBytes(), 0u);  // released by the frame without statistics
  // ME-Ray, which counts nothing more in a statistics frame, says so.
  EXPECT_FALSE(makeMeRay(options)->hasStatistics());
}

TEST(EmeRay, RejectsUnknownOption) {
  EXPECT_THROW(createRenderer("emeray", Options::parse({"nosuchoption=1"})), InputError);
  // The old histogram option: replaced by the statistics frame (Renderer::setStatistics).
  EXPECT_THROW(createRenderer("emeray", Options::parse({"histogram=true"})), InputError);
}

}  // namespace
}  // namespace umvr
