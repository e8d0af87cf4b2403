// ZSweep against the reference on the hard scenes, its memory accounting, its options, and
// the independence of the image from the compositing schedule.
#include "zsweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../common/error.h"
#include "../common/hard_scenes.h"
#include "../common/registry.h"
#include "../common/synthetic.h"
#include "../reference/compare.h"
#include "../reference/reference.h"

namespace umvr {
namespace {

TEST(ZSweep, AgreesWithReferenceOnHardScenes) {
  for (const HardScene& scene : hardScenes(33)) {
    SCOPED_TRACE(scene.name);
    CountingResource memory;
    ZSweepRenderer zsweep;
    const Agreement a = compareWithReference(zsweep, memory, scene, IntegratorKind::Exact);
    std::printf("%-20s maxAbsDiff %.3g  units %.0f  maxList %.0f  flushes %.0f  segments %llu  degenerate %llu\n",
                scene.name.c_str(), a.maxAbsDiff, a.stats.extra.at("unitsInserted"), a.stats.extra.at("maxPixelList"),
                a.stats.extra.at("flushes"), (unsigned long long)a.stats.segments,
                (unsigned long long)a.stats.degenerateEvents);
    EXPECT_LE(a.maxAbsDiff, 1e-6);
    EXPECT_EQ(a.pixelsOver1e6, 0u);
    EXPECT_EQ(a.stats.nanPixels, 0u);
    EXPECT_GT(a.stats.segments, 0u);
    if (scene.degenerateView) {
      EXPECT_GT(a.stats.degenerateEvents, 0u);
    }
  }
}

// Each pixel's units are its ray's cell crossings, so ZSweep reaches the same pixels as the
// reference and, where no ray meets a vertex or an edge, hands the integrator exactly the
// reference's segments. Where one does, the units at that point share one depth and their
// order among themselves is arbitrary: zero-length segments there may be counted or not
// (they contribute nothing), so only the pixels are compared.
TEST(ZSweep, SegmentsAreTheCellCrossings) {
  for (const HardScene& scene : hardScenes(33)) {
    SCOPED_TRACE(scene.name);
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    CountingResource refMemory, memory;
    ReferenceRenderer ref;
    ref.prepare(scene.mesh, refMemory);
    Image refImage(scene.view.imageWidth, scene.view.imageHeight), image = refImage;
    FrameStats refStats, stats;
    ref.render(scene.view, integrator, refImage, refStats);
    ZSweepRenderer zsweep;
    zsweep.prepare(scene.mesh, memory);
    zsweep.render(scene.view, integrator, image, stats);
    EXPECT_EQ(stats.rays, refStats.rays);
    if (stats.degenerateEvents == 0) {
      EXPECT_EQ(stats.segments, refStats.segments);
    } else {
      // tunnel-end-on: 4,512 vs 4,608 since ties are ordered enders first (fewer zero-length
      // segments between a boundary exit and an entry at one depth).
      EXPECT_NEAR(double(stats.segments), double(refStats.segments), 0.03 * double(refStats.segments));
    }
  }
}

TEST(ZSweep, MemoryReportMatchesCountingResource) {
  const std::vector<HardScene> scenes = hardScenes(33);
  for (const char* name : {"tunnel-oblique", "hex-nonplanar"}) {
    SCOPED_TRACE(name);
    const HardScene* scene = nullptr;
    for (const auto& s : scenes)
      if (s.name == name) scene = &s;
    ASSERT_NE(scene, nullptr);
    CountingResource memory;
    {
      ZSweepRenderer zsweep;
      const Integrator integrator(IntegratorKind::Psi1024, scene->tf);
      zsweep.prepare(scene->mesh, memory);
      // Two frames of different sizes: the per-pixel arrays are reallocated once.
      Image small(17, 17), image(scene->view.imageWidth, scene->view.imageHeight);
      View v = scene->view;
      v.imageWidth = v.imageHeight = 17;
      FrameStats stats;
      zsweep.render(v, integrator, small, stats);
      zsweep.render(scene->view, integrator, image, stats);
      const MemoryReport report = zsweep.memory();
      ASSERT_GE(report.entries.size(), 7u);
      EXPECT_EQ(report.find("pixelAccum"), nullptr);  // segments go into the image, as in the paper
      std::uint64_t sum = 0;
      for (const MemoryEntry& e : report.entries) {
        SCOPED_TRACE(e.name);
        const CountingResource::Named* n = memory.find(e.name);
        ASSERT_NE(n, nullptr);
        EXPECT_NEAR(double(e.currentBytes), double(n->currentBytes()), 0.01 * double(n->currentBytes()) + 1);
        EXPECT_NEAR(double(e.peakBytes), double(n->peakBytes()), 0.01 * double(n->peakBytes()) + 1);
        sum += e.currentBytes;
      }
      EXPECT_NEAR(double(sum), double(memory.currentBytes()), 0.01 * double(memory.currentBytes()));
      EXPECT_NEAR(double(report.peakTotalBytes), double(memory.peakBytes()), 0.01 * double(memory.peakBytes()));
      EXPECT_GT(stats.extra.at("peakPixelListBytes"), 0.0);
    }
    EXPECT_EQ(memory.currentBytes(), 0u);  // everything went back through the resource
  }
}

TEST(ZSweep, RejectsUnknownOptions) {
  EXPECT_THROW(createRenderer("zsweep", Options::parse({"bogus=1"})), InputError);
  EXPECT_THROW(createRenderer("zsweep", Options::parse({"flush=sometimes"})), InputError);
  EXPECT_THROW(createRenderer("zsweep", Options::parse({"precision=float"})), InputError);
  EXPECT_NO_THROW(createRenderer("zsweep", Options::parse({"flush=end"})));
}

// The compositing schedule changes how long the lists grow and how often they are flushed,
// and the image only by the float rounding of the frame buffer between flushes (as in the
// paper, segments are composited into the image itself).
TEST(ZSweep, ImageDoesNotDependOnFlushPolicy) {
  Mesh mesh = makeShape("tunnel", 10, GridSplit::Tet6);
  View view = fitView(mesh, {-0.3, -0.5, -0.8}, {0, 1, 0}, 48, 40);
  const auto [lo, hi] = mesh.scalarRange();
  const Integrator integrator(IntegratorKind::Psi1024,
                              TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal()));
  Image images[3];
  FrameStats stats[3];
  const char* policies[3] = {"flush=target", "flush=vertex", "flush=end"};
  for (int k = 0; k < 3; ++k) {
    CountingResource memory;
    auto r = createRenderer("zsweep", Options::parse({policies[k]}));
    r->prepare(mesh, memory);
    images[k] = Image(view.imageWidth, view.imageHeight);
    r->render(view, integrator, images[k], stats[k]);
  }
  EXPECT_LE(maxAbsDifference(images[0], images[1]), 1e-6);
  EXPECT_LE(maxAbsDifference(images[0], images[2]), 1e-6);
  EXPECT_GT(images[0].data()[std::size_t(20 * 48 + 24) * 4 + 3], 0.0f);  // the mesh is in view
  // The schedules really differ: per-vertex flushing flushes most, "end" once, and holding
  // everything to the end makes the longest lists.
  EXPECT_GT(stats[1].extra.at("flushes"), stats[0].extra.at("flushes"));
  EXPECT_GT(stats[0].extra.at("flushes"), 1.0);
  EXPECT_EQ(stats[2].extra.at("flushes"), 1.0);
  EXPECT_GT(stats[2].extra.at("maxPixelList"), stats[0].extra.at("maxPixelList"));
  EXPECT_LE(stats[1].extra.at("maxPixelList"), stats[0].extra.at("maxPixelList"));
  for (int k = 1; k < 3; ++k) EXPECT_EQ(stats[k].segments, stats[0].segments);
}

// bands=N sweeps the screen band after band: every pixel gets the units and flushes of the
// whole-screen sweep, so the image is the same bit for bit, with lists of one band's size.
TEST(ZSweep, BandsGiveTheImageOfTheWholeScreenSweep) {
  for (const HardScene& scene : hardScenes(33)) {
    SCOPED_TRACE(scene.name);
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    Image whole(scene.view.imageWidth, scene.view.imageHeight);
    FrameStats wholeStats;
    CountingResource wholeMemory;
    ZSweepRenderer one(ZSweepFlush::Target, 1);
    one.prepare(scene.mesh, wholeMemory);
    one.render(scene.view, integrator, whole, wholeStats);
    const int width = scene.view.imageWidth, height = scene.view.imageHeight;
    // bands=N fixes the count, bandPixels=N the size (the count follows the image): N / width
    // rows, at least one.
    for (const auto& [option, bands] : std::vector<std::pair<std::string, int>>{
             {"bands=2", 2},
             {"bands=5", 5},
             {"bands=64", 64},
             {"bandPixels=1", height},
             {"bandPixels=" + std::to_string(7 * width + width - 1), (height + 6) / 7},
             {"bandPixels=" + std::to_string((height - 1) * width), 2}}) {
      SCOPED_TRACE(option);
      CountingResource memory;
      auto banded = createRenderer("zsweep", Options::parse({option}));
      banded->prepare(scene.mesh, memory);
      Image image(scene.view.imageWidth, scene.view.imageHeight);
      FrameStats stats;
      banded->render(scene.view, integrator, image, stats);
      ASSERT_EQ(image.data(), whole.data());
      EXPECT_EQ(stats.extra.at("bands"), std::min(bands, height));
      EXPECT_EQ(wholeStats.extra.at("bands"), 1);
      EXPECT_EQ(stats.segments, wholeStats.segments);
      EXPECT_EQ(stats.degenerateEvents, wholeStats.degenerateEvents);
      EXPECT_EQ(stats.extra.at("unitsInserted"), wholeStats.extra.at("unitsInserted"));
      // One band's lists at a time.
      auto listBytes = [](const Renderer& r) {
        for (const auto& e : r.memory().entries)
          if (e.name == "pixelLists") return e.currentBytes;
        return std::uint64_t(0);
      };
      EXPECT_LT(listBytes(*banded), listBytes(one));
    }
  }
}

TEST(ZSweep, RejectsBadBands) {
  // Each bad option list, and the text its error must hold (the option it names).
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"bands=-1"}, "--option bands="},
      {{"bands=4097"}, "--option bands="},
      {{"bands=two"}, "--option bands="},
      {{"bands="}, "--option bands="},
      {{"bands=2x"}, "--option bands="},
      {{"bandPixels=-1"}, "--option bandPixels="},
      {{"bandPixels=268435457"}, "--option bandPixels="},
      {{"bandPixels=1.5"}, "--option bandPixels="},
      {{"bandPixels="}, "--option bandPixels="},
      // Both at once would leave one of them silently unused.
      {{"bands=4", "bandPixels=16384"}, "bands=4 and --option bandPixels=16384"}};
  for (const auto& [options, message] : bad) {
    SCOPED_TRACE(options.back());
    try {
      createRenderer("zsweep", Options::parse(options));
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  for (const char* good : {"bands=0", "bands=4096", "bandPixels=0", "bandPixels=268435456"})
    EXPECT_NO_THROW(createRenderer("zsweep", Options::parse({good}))) << good;
}

TEST(ZSweep, EarlyTerminationStopsCompositing) {
  Mesh mesh = makeShape("cube", 8, GridSplit::Tet5);
  View view = fitView(mesh, {0.1, -0.2, -1}, {0, 1, 0}, 24, 24);
  const auto [lo, hi] = mesh.scalarRange();
  // Opaque enough that every ray through the middle saturates.
  const Integrator integrator(IntegratorKind::Psi1024,
                              TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal() / 200), true);
  const Integrator full(IntegratorKind::Psi1024, integrator.transferFunction(), false);
  CountingResource memory;
  ZSweepRenderer zsweep;
  zsweep.prepare(mesh, memory);
  Image a(24, 24), b(24, 24);
  FrameStats early, all;
  zsweep.render(view, integrator, a, early);
  zsweep.render(view, full, b, all);
  EXPECT_LT(early.segments, all.segments);
  EXPECT_LE(maxAbsDifference(a, b), 1.5e-3);  // what is left after alpha 0.999
  EXPECT_GE(a.pixel(12, 12)[3], 0.999f);
}

}  // namespace
}  // namespace umvr
