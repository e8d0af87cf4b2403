#include "parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace umvr {
namespace {

// Every pixel is in exactly one tile, for square tiles, bands and the whole image.
TEST(TileGrid, CoversEveryPixelOnce) {
  for (const TileGrid& grid : {TileGrid(21, 17, 5), TileGrid(21, 17, 21, 4), TileGrid::whole(21, 17),
                               TileGrid::forThreads(21, 17, 3, 64), TileGrid::forThreads(1024, 1024, 2, 64)}) {
    const int w = grid.tile(grid.count() - 1).i1 + 1, h = grid.tile(grid.count() - 1).j1 + 1;
    std::vector<int> seen(std::size_t(w) * h, 0);
    for (int k = 0; k < grid.count(); ++k) {
      const PixelRange t = grid.tile(k);
      for (int j = t.j0; j <= t.j1; ++j)
        for (int i = t.i0; i <= t.i1; ++i) ++seen[std::size_t(j) * w + i];
    }
    for (const int n : seen) EXPECT_EQ(n, 1);
  }
  EXPECT_EQ(TileGrid::whole(21, 17).count(), 1);
  EXPECT_GE(TileGrid::forThreads(21, 17, 3, 64).count(), 8);
  EXPECT_EQ(TileGrid::forThreads(1024, 1024, 2, 64).tileWidth(), 64);
}

// Each piece runs once, on a thread index below the count returned, which is capped by the
// number of pieces.
TEST(ParallelFor, RunsEveryPieceOnceOnDenseThreadIndices) {
  for (const int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> runs(100);
    std::atomic<int> badThread{0};
    const int used = parallelFor(100, threads, [&](int k, int t) {
      ++runs[std::size_t(k)];
      if (t < 0 || t >= threads) ++badThread;
    });
    EXPECT_EQ(used, threads);
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    EXPECT_EQ(badThread.load(), 0);
  }
  EXPECT_EQ(parallelFor(2, 8, [](int, int) {}), 2);
}

// Two processes claiming from one queue: every piece runs once, and a process stuck on its
// first piece leaves the rest to the other (the balance a static interleave cannot give).
TEST(ParallelFor, ProcessesSharingAQueueTakeEveryPieceOnceAndBalance) {
  constexpr int kPieces = 40;
  LocalPieceQueue queue(2);
  std::vector<std::atomic<int>> runs(kPieces);
  std::atomic<int> fastPieces{0}, slowPieces{0};
  std::atomic<bool> fastDone{false};
  auto process = [&](int part, int threads) {
    const FrameShare share{part, 2, &queue};
    EXPECT_EQ(share.count(kPieces), kPieces);
    parallelFor(kPieces, share, threads, [&](int k, int) {
      ++runs[std::size_t(k)];
      if (part == 1) return void(++fastPieces);
      ++slowPieces;
      while (!fastDone.load()) std::this_thread::yield();  // hold this piece until the other is done
    });
    if (part == 1) fastDone = true;
  };
  for (int frame = 0; frame < 2; ++frame) {  // the queue restarts for every frame
    for (auto& r : runs) r = 0;
    fastPieces = slowPieces = 0, fastDone = false;
    std::thread slow(process, 0, 1), fast(process, 1, 2);
    slow.join(), fast.join();
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << "frame " << frame;
    EXPECT_LE(slowPieces.load(), 1) << "frame " << frame;
    EXPECT_EQ(fastPieces + slowPieces, kPieces);
  }
}

}  // namespace
}  // namespace umvr
