// The split of a frame over threads, shared by every renderer (oneTBB underneath). The work
// is cut into pieces whose result does not depend on which thread runs them or in which
// order (rows, or screen tiles that own their pixels), so the image is the same for every
// thread count. `thread` is a dense index in [0, threads) unique among the calls running at
// once, for indexing per-thread structures allocated before the frame.
#pragma once
#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "view.h"

namespace umvr {

// The image cut into tiles of tileWidth × tileHeight pixels, row-major (edge tiles are
// smaller).
class TileGrid {
 public:
  TileGrid(int imageWidth, int imageHeight, int tileWidth, int tileHeight)
      : width_(imageWidth), height_(imageHeight), tileWidth_(std::max(1, tileWidth)),
        tileHeight_(std::max(1, tileHeight)), columns_((imageWidth + tileWidth_ - 1) / tileWidth_),
        rows_((imageHeight + tileHeight_ - 1) / tileHeight_) {}
  TileGrid(int imageWidth, int imageHeight, int tileSize) : TileGrid(imageWidth, imageHeight, tileSize, tileSize) {}
  // The whole image as one tile (the one-thread case of the tiled renderers).
  static TileGrid whole(int imageWidth, int imageHeight) {
    return TileGrid(imageWidth, imageHeight, imageWidth, imageHeight);
  }

  // The tiles for a frame on `threads` threads: the whole image for one thread, else square
  // tiles of at most maxTileSize, about 32 per thread or more: the last piece a thread
  // or rank takes decides when the frame ends (VF-Ray, Blunt 1024², two ranks: with 8 per
  // thread, 16 tiles of 256², one rank waited 0.09 s of a 0.7 s frame for the other; with 32, 64
  // tiles, they ended 2 ms apart, for 11 % more faces created at tile borders than with 16
  // tiles, 21 % more than with one).
  static TileGrid forThreads(int imageWidth, int imageHeight, int threads, int maxTileSize) {
    if (threads <= 1) return whole(imageWidth, imageHeight);
    const double perTile = double(imageWidth) * double(imageHeight) / (32.0 * threads);
    const int side = std::clamp(int(std::ceil(std::sqrt(perTile))), 1, std::max(1, maxTileSize));
    return TileGrid(imageWidth, imageHeight, side);
  }

  int count() const { return columns_ * rows_; }
  PixelRange tile(int k) const {
    const int ci = k % columns_, cj = k / columns_;
    return {ci * tileWidth_, std::min(width_, (ci + 1) * tileWidth_) - 1, cj * tileHeight_,
            std::min(height_, (cj + 1) * tileHeight_) - 1};
  }
  int tileWidth() const { return tileWidth_; }
  int tileHeight() const { return tileHeight_; }

 private:
  int width_, height_, tileWidth_, tileHeight_, columns_, rows_;
};

// One T per thread, each on cache lines of its own: the counters a thread bumps at every
// cell step must not share a line with another thread's (that false sharing cost VF-Ray a
// third more CPU time on two threads). 128 B: adjacent-line prefetchers pair 64 B lines.
template <class T>
class PerThread {
 public:
  explicit PerThread(int threads) : slots_(std::size_t(std::max(1, threads))) {}
  T& operator[](std::size_t t) { return slots_[t].value; }
  const T& operator[](std::size_t t) const { return slots_[t].value; }
  std::size_t size() const { return slots_.size(); }

 private:
  struct alignas(128) Slot {
    T value{};
  };
  std::vector<Slot> slots_;
};

// Threads a frame of `pieces` independent pieces runs on: no more than there are pieces.
inline int threadsFor(int pieces, int threads) { return std::max(1, std::min(threads, pieces)); }

// Pieces of one frame handed out one at a time to the processes rendering it together (MPI
// ranks): a process whose pieces were cheap, or whose core is faster, takes more, so ranks
// finish together as threads do (a static interleave splits the work evenly, not the time:
// Bunyk on SPX 1024², two ranks with the queue did 42.4M and 33.4M cell steps and finished 2 ms
// apart). next() may be called from several threads at once.
class PieceQueue {
 public:
  virtual ~PieceQueue() = default;
  // Collective: every process calls it once per frame, with the same n, before next().
  virtual void start(int pieces) = 0;
  // An unclaimed piece of [0, pieces), or -1 when every piece is claimed.
  virtual int next() = 0;
};

// A PieceQueue for "processes" that are threads of this one: the contract MPI's queue keeps
// (harness/mpi_module.cpp), testable without launching ranks.
class LocalPieceQueue : public PieceQueue {
 public:
  explicit LocalPieceQueue(int processes) : frameStart_(std::max(1, processes), Reset{this}) {}
  void start(int pieces) override {
    pieces_.store(pieces, std::memory_order_relaxed);
    frameStart_.arrive_and_wait();
  }
  int next() override {
    const int k = next_.fetch_add(1, std::memory_order_relaxed);
    return k < pieces_.load(std::memory_order_relaxed) ? k : -1;
  }

 private:
  // Runs once, when every process has arrived, i.e. is done with the last frame's pieces.
  struct Reset {
    LocalPieceQueue* queue;
    void operator()() noexcept { queue->next_.store(0, std::memory_order_relaxed); }
  };
  std::atomic<int> pieces_{0}, next_{0};
  std::barrier<Reset> frameStart_;
};

// The part of a frame one process renders when `parts` processes render it together (MPI
// ranks, sort-first). With a queue, the pieces it claims from it; without, of a frame cut
// into n pieces (tiles, bands, rows), the pieces k with k % parts == part: interleaved, so
// that every process gets pieces from all over the image. The others' pixels stay cleared,
// so the processes' images add up to the whole frame exactly (x + 0 == x).
struct FrameShare {
  int part = 0, parts = 1;
  PieceQueue* queue = nullptr;
  // How many of n pieces this part may render (all of them when they are claimed), and the
  // piece index of its k-th one when they are interleaved.
  int count(int n) const {
    if (queue && parts > 1) return n;
    return part < n ? (n - part + parts - 1) / parts : 0;
  }
  int piece(int k) const { return part + k * parts; }
};

// f(piece, thread) for every piece in [0, n), on threadsFor(n, threads) threads (the calling
// thread alone when that is one). Returns the thread count used.
template <class F>
int parallelFor(int n, int threads, F&& f) {
  const int used = threadsFor(n, threads);
  if (used == 1) {
    for (int k = 0; k < n; ++k) f(k, 0);
    return 1;
  }
  tbb::task_arena arena(used);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 1), [&](const tbb::blocked_range<int>& r) {
      const int thread = tbb::this_task_arena::current_thread_index();
      for (int k = r.begin(); k != r.end(); ++k) f(k, thread);
    }, tbb::simple_partitioner());
  });
  return used;
}

// f(piece, thread) for every piece of [0, n) that `share` owns; returns the thread count used.
template <class F>
int parallelFor(int n, FrameShare share, int threads, F&& f) {
  if (!share.queue || share.parts <= 1)
    return parallelFor(share.count(n), threads, [&](int k, int thread) { f(share.piece(k), thread); });
  // Claim pieces until none is left, on every thread of this process.
  share.queue->start(n);
  const int used = threadsFor(n, threads);
  parallelFor(used, used, [&](int, int thread) {
    for (int k = share.queue->next(); k >= 0; k = share.queue->next()) f(k, thread);
  });
  return used;
}

// f(tile, thread) for every tile of `grid` (that `share` owns); returns the thread count used.
template <class F>
int parallelTiles(const TileGrid& grid, FrameShare share, int threads, F&& f) {
  return parallelFor(grid.count(), share, threads, [&](int k, int thread) { f(grid.tile(k), thread); });
}
template <class F>
int parallelTiles(const TileGrid& grid, int threads, F&& f) {
  return parallelTiles(grid, FrameShare{}, threads, std::forward<F>(f));
}

}  // namespace umvr
