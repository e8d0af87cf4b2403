// Threads and processes cut a frame without changing one bit of it (issue 13): every
// algorithm, on the hard and the irregular scenes (re-entry, zero-volume cells, seams), gives
// the image of one thread with 3 threads, and the FrameShares of 2 or 3 processes (MPI
// ranks, with 2 or 1 threads each, interleaved or claimed from one queue) hold disjoint
// pixels that add up to it exactly.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <utility>

#include "common/hard_scenes.h"
#include "common/irregular_scenes.h"
#include "common/registry.h"

namespace umvr {
namespace {

class FrameSplit : public ::testing::TestWithParam<std::string> {};

std::vector<HardScene> scenes() {
  std::vector<HardScene> all = hardScenes(23);
  for (HardScene& s : irregularScenes(29)) all.push_back(std::move(s));
  return all;
}

Image render(const std::string& key, const HardScene& scene, const Integrator& integrator, int threads,
             FrameShare share, FrameStats& stats) {
  CountingResource memory;
  auto r = createRenderer(key, Options{});
  r->setThreads(threads);
  r->setShare(share);
  r->prepare(scene.mesh, memory);
  Image image(scene.view.imageWidth, scene.view.imageHeight);
  r->render(scene.view, integrator, image, stats);
  return image;
}

bool sameBits(const Image& a, const Image& b) {
  return a.data().size() == b.data().size() &&
         std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0;
}

TEST_P(FrameSplit, ThreadsAndSharesGiveTheSameImage) {
  const std::string key = GetParam();
  const bool hexes = createRenderer(key, Options{})->capabilities().hexes;
  for (const HardScene& scene : scenes()) {
    if (scene.mesh.cellType == CellType::Hex && !hexes) continue;
    const Integrator integrator(IntegratorKind::Psi1024, scene.tf);  // its table is built once per scene
    FrameStats oneStats;
    const Image one = render(key, scene, integrator, 1, {}, oneStats);
    ASSERT_GT(oneStats.rays, 0u) << scene.name << ": the scene must show something";
    for (const int threads : {3}) {  // 2 and 3 on the hard scenes: ImageIsTheSameForEveryThreadCount
      FrameStats stats;
      EXPECT_TRUE(sameBits(render(key, scene, integrator, threads, {}, stats), one)) << key << " on " << scene.name << ", " << threads << " threads";
      EXPECT_EQ(stats.threads, threads) << key << " on " << scene.name;
    }
    // Static interleaved shares, and shares claimed from one queue by processes rendering
    // at once (as MPI ranks do).
    struct Split {
      int parts, threads;
      bool queued;
    };
    for (const Split split : {Split{2, 2, false}, Split{3, 1, false}, Split{2, 2, true}}) {
      const std::string what = key + " on " + scene.name + ", " + std::to_string(split.parts) + " parts x " +
                               std::to_string(split.threads) + " threads" + (split.queued ? ", queued" : "");
      LocalPieceQueue queue(split.parts);
      std::vector<Image> images(std::size_t(split.parts));
      std::vector<FrameStats> stats(std::size_t(split.parts));
      auto renderPart = [&](int part) {
        const FrameShare share{part, split.parts, split.queued ? &queue : nullptr};
        images[std::size_t(part)] = render(key, scene, integrator, split.threads, share, stats[std::size_t(part)]);
      };
      if (split.queued) {
        std::vector<std::thread> processes;
        for (int part = 0; part < split.parts; ++part) processes.emplace_back(renderPart, part);
        for (std::thread& p : processes) p.join();
      } else {
        for (int part = 0; part < split.parts; ++part) renderPart(part);
      }
      Image sum(scene.view.imageWidth, scene.view.imageHeight);
      std::uint64_t rays = 0;
      std::size_t overlaps = 0, partsWithPixels = 0;
      for (int part = 0; part < split.parts; ++part) {
        const Image& mine = images[std::size_t(part)];
        rays += stats[std::size_t(part)].rays;
        bool any = false;
        for (int j = 0; j < mine.height(); ++j)
          for (int i = 0; i < mine.width(); ++i) {
            const float* p = mine.pixel(i, j);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0) continue;
            any = true;
            float* s = sum.pixel(i, j);
            if (s[0] != 0 || s[1] != 0 || s[2] != 0 || s[3] != 0) ++overlaps;
            for (int c = 0; c < 4; ++c) s[c] += p[c];
          }
        partsWithPixels += any;
      }
      EXPECT_EQ(overlaps, 0u) << what << ": two shares wrote one pixel";
      // Claimed pieces go to whoever asks first: one process may take them all.
      if (!split.queued) {
        EXPECT_GE(partsWithPixels, 2u) << what << ": the work was not shared";
      }
      EXPECT_TRUE(sameBits(sum, one)) << what;
      EXPECT_EQ(rays, oneStats.rays) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, FrameSplit, ::testing::ValuesIn(algorithmKeys()), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace umvr
