// The traversal shared by ME-Ray and EME-Ray (Pina, Bentes, Farias 2007), which differ only
// in the face store (ARCHITECTURE.md §4). RayCaster<FaceStore> is the whole renderer; FaceStore
// supplies face parameters:
//
//   static constexpr std::string_view kAlgorithm;      registry key
//   struct Config; static Config takeOptions(Options&);
//   FaceStore(CountingResource&, Config)
//   static constexpr bool kHasStatistics;             whether a statistics frame collects more
//   void beginFrame(const FaceContext&, std::size_t cellFaces, bool statistics)
//   FaceParams<double> or const&  params(cellFace, acrossCellFace, tri, FrameStats&)
//   void endFrame(FrameStats&)
//   static bool sharedByThreads(const Config&); void setConcurrent(bool)   (one store, all threads)
//   std::uint64_t bytes() const, framePeakBytes() const (the algorithm's, statistics excluded)
//   std::uint64_t statisticsPeakBytes() const; void addMemory(vector<MemoryEntry>&)
// With --threads N the pixels are cut into tiles and each thread has its own FaceStore, or
// with a store that says sharedByThreads (ME-Ray's store=shared) all threads use one, made
// safe for concurrent calls; the entry lists use store 0.
//
// Per frame: project the vertices ("viewVertices", 24 B/vertex), build the per-pixel entry
// lists (entry_lists.h), then for each pixel (in the shared screen order, screen_order.h) and
// each entry in depth order walk the cells: the exit is the cell's other triangle that holds
// the pixel's perturbed point with triangleHit == +1 (a tet has exactly one; a hex that is not
// convex may have two, and the exit is the nearest beyond the entry depth), the segment's depth
// and scalar come from the exit face's parameters, the integrator takes it,
// and the walk moves to neighbours[...]. After a boundary exit the walk goes on with the
// pixel's next entry (every entry is walked). A ray that finds no exit or exceeds
// 2·cells + 64 steps is counted in unresolvedPixels and never loops.
#pragma once
#include <algorithm>
#include <memory>
#include <memory_resource>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "../common/face_params.h"
#include "../common/options.h"
#include "../common/parallel.h"
#include "../common/renderer.h"
#include "../common/screen_order.h"
#include "../common/tet_exit.h"
#include "cell_adjacency.h"
#include "discard_resize.h"
#include "entry_lists.h"
#include "face_context.h"

namespace umvr {

template <class FaceStore>
class RayCaster final : public Renderer {
 public:
  explicit RayCaster(Options& options) : config_(FaceStore::takeOptions(options)) {}

  std::string_view name() const override { return FaceStore::kAlgorithm; }
  Capabilities capabilities() const override { return {true, true, true, true}; }
  bool hasStatistics() const override { return FaceStore::kHasStatistics; }

  void prepare(const Mesh& mesh, CountingResource& memory) override {
    stores_.clear();
    frame_.reset();
    adjacency_.reset();
    mesh_ = &mesh;
    adjacency_ = std::make_unique<CellAdjacency>(mesh, memory);
    frame_ = std::make_unique<Frame>(memory);
    memory_ = &memory;
    stores_.push_back(std::make_unique<FaceStore>(memory, config_));
    peakTotalBytes_ = adjacency_->bytes() + stores_[0]->bytes();
    peakViewVertexBytes_ = peakEntryBytes_ = peakOffsetBytes_ = 0;
  }

  void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) override {
    if (!mesh_) throw std::logic_error(std::string(name()) + ": render() before prepare()");
    if (mesh_->cellType == CellType::Tet)
      renderFrame<4>(view, integrator, image, stats);
    else
      renderFrame<12>(view, integrator, image, stats);
  }

  MemoryReport memory() const override {
    MemoryReport r;
    if (!adjacency_) return r;
    adjacency_->addMemory(r.entries);
    r.entries.push_back({"viewVertices", Lifetime::PerFrame, capacityBytes(frame_->viewVertices), peakViewVertexBytes_});
    r.entries.push_back({"pixelEntryOffsets", Lifetime::PerFrame, capacityBytes(frame_->lists.offsets), peakOffsetBytes_});
    r.entries.push_back({"pixelEntries", Lifetime::PerFrame, capacityBytes(frame_->lists.entries), peakEntryBytes_});
    // Per-thread stores appear once, under their names, with the bytes of all threads.
    for (const auto& store : stores_) {
      std::vector<MemoryEntry> mine;
      store->addMemory(mine);
      mergeMemoryEntries(r.entries, mine);
    }
    r.peakTotalBytes = peakTotalBytes_;
    for (const auto& store : stores_) r.statisticsPeakBytes += store->statisticsPeakBytes();
    return r;
  }

 private:
  struct Frame {
    explicit Frame(CountingResource& memory) : viewVertices(memory.named("viewVertices")), lists(memory) {}
    std::pmr::vector<ViewPoint<double>> viewVertices;
    EntryLists lists;
  };

  template <int kFaces>
  void renderFrame(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) {
    const Mesh& mesh = *mesh_;
    const Camera camera(view);
    const int width = view.imageWidth, height = view.imageHeight;
    resizeDiscarding(frame_->viewVertices, mesh.points.size());
    projectVertices<double>(camera, mesh, frame_->viewVertices);
    const std::size_t cellFaces = mesh.cellCount() * kFaces;
    // One face store per thread, or one for all (README.md, Threads, compares the two).
    const TileGrid grid = TileGrid::forThreads(width, height, cutThreads(), kTileSize);
    const int threadCount = threadsFor(share().count(grid.count()), threads());
    const bool shared = FaceStore::sharedByThreads(config_);
    const int storeCount = shared ? 1 : threadCount;
    while (int(stores_.size()) < storeCount) stores_.push_back(std::make_unique<FaceStore>(*memory_, config_));
    const FaceContext ctx{frame_->viewVertices.data(), mesh.scalars.data()};
    for (int t = 0; t < storeCount; ++t) stores_[std::size_t(t)]->beginFrame(ctx, cellFaces, statistics());
    buildEntryLists<kFaces>(mesh, adjacency_->neighbours.data(), frame_->viewVertices.data(), width, height,
                            frame_->lists, *stores_[0], stats);
    if (shared) stores_[0]->setConcurrent(threadCount > 1);

    const std::uint32_t* offsets = frame_->lists.offsets.data();
    const PixelEntry* entries = frame_->lists.entries.data();
    const std::uint64_t stepLimit = 2 * std::uint64_t(mesh.cellCount()) + 64;
    PerThread<FrameStats> perThread(threadCount);
    stats.threads = parallelTiles(grid, share(), threadCount, [&](const PixelRange& tile, int t) {
      FrameStats& ts = perThread[std::size_t(t)];
      FaceStore& store = *stores_[shared ? 0 : std::size_t(t)];
      forEachPixelInScreenOrder(tile, [&](int i, int j) {
        const std::size_t pixel = std::size_t(j) * width + i;
        const PixelEntry* b = entries + offsets[pixel];
        const PixelEntry* e = entries + offsets[pixel + 1];
        if (b == e) return;
        ++ts.rays;
        Rgba px;
        if (!traceRay<kFaces>(Camera::pixelCenter(i, j), b, e, stepLimit, integrator, store, px, ts))
          ++ts.unresolvedPixels;
        image.set(i, j, px);
      });
    });
    for (std::size_t t = 0; t < perThread.size(); ++t) stats.add(perThread[t]);
    std::uint64_t storePeakBytes = 0;
    for (int t = 0; t < storeCount; ++t) {
      stores_[std::size_t(t)]->endFrame(stats);
      storePeakBytes += stores_[std::size_t(t)]->framePeakBytes();
    }
    stats.nanPixels = image.nanPixels();
    stats.extra["entries"] += double(frame_->lists.entries.size());
    stats.extra["maxEntriesPerPixel"] = std::max(stats.extra["maxEntriesPerPixel"], double(frame_->lists.maxPerPixel));

    // Everything but the face store is at its final size before the store grows, so the
    // frame's peak is the fixed part plus the store's own peak.
    peakViewVertexBytes_ = std::max(peakViewVertexBytes_, capacityBytes(frame_->viewVertices));
    peakOffsetBytes_ = std::max(peakOffsetBytes_, capacityBytes(frame_->lists.offsets));
    peakEntryBytes_ = std::max(peakEntryBytes_, capacityBytes(frame_->lists.entries));
    peakTotalBytes_ = std::max(peakTotalBytes_, adjacency_->bytes() + capacityBytes(frame_->viewVertices) +
                                                    frame_->lists.bytes() + storePeakBytes);
  }

  // Walk one pixel's ray through its entry list; false when it lost its way.
  template <int kFaces>
  bool traceRay(P2 p, const PixelEntry* entry, const PixelEntry* end, std::uint64_t stepLimit,
                const Integrator& integrator, FaceStore& store, Rgba& px, FrameStats& stats) {
    const Mesh& mesh = *mesh_;
    const std::uint32_t* neighbours = adjacency_->neighbours.data();
    const ViewPoint<double>* vv = frame_->viewVertices.data();
    bool resolved = true;
    SegmentCarry carry;
    auto point = [vv](std::uint32_t w) { return P2{vv[w].u, vv[w].v}; };
    auto hit = [&](const Tri& t) {
      return triangleHit(t[0], point(t[0]), t[1], point(t[1]), t[2], point(t[2]), p, stats.degenerateEvents);
    };
    while (entry != end) {
      std::uint32_t cf = entry->cellFace;
      double zIn = entry->depth;
      const Tri entryTri = cellTriangle<kFaces>(mesh, cf / kFaces, cf % kFaces);
      double sIn = store.params(cf, CellAdjacency::kNoCell, entryTri, stats).scalarAt(p);
      // The tet walk's entry triangle, clockwise in view space with p inside: the boundary
      // face's outward triangle, then the previous exit reversed (as VF-Ray's walk carries it).
      // Both are the cell's own outward face in a valid mesh; across a fold (two cells on one
      // side of their shared face) the cell's own would be counter-clockwise, and tetExit's
      // decision would then differ from VF-Ray's.
      Tri in3 = entryTri;
      for (;;) {
        const std::uint32_t cell = cf / kFaces, in = cf % kFaces;
        std::uint32_t out;
        Tri outTri;
        if constexpr (kFaces == 4) {
          // The shared tet exit from the entry triangle. A cell where no back face holds p (a
          // folded or inverted cell) ends the ray as unresolved instead of walking on through it.
          const TetExit e = tetExit(mesh.cells.data() + std::size_t(cell) * 4, in3[0], in3[1], in3[2], point, p);
          if (e.degenerate) ++stats.degenerateEvents;
          if (e.face < 0) {
            resolved = false;
            break;
          }
          out = std::uint32_t(e.face);
          outTri = Tri{e.b, e.a, e.d};
          in3 = Tri{e.a, e.b, e.d};
        } else {
          Tri tris[12];
          cellTriangles(mesh, cell, tris);
          std::uint32_t backs[12];
          int backCount = 0;
          for (std::uint32_t f = 0; f < 12; ++f)
            if (f != in && hit(tris[f]) == 1) backs[backCount++] = f;
          if (backCount == 0) {
            resolved = false;
            break;
          }
          out = backs[0];
          if (backCount > 1) {
            // A non-convex hex: the nearest back hit beyond the entry (the farthest one if
            // rounding put them all in front of it).
            double best = INFINITY, farthest = -INFINITY;
            std::uint32_t bestFace = backs[0], farthestFace = backs[0];
            for (int k = 0; k < backCount; ++k) {
              const std::uint32_t f = backs[k], cfk = cell * 12 + f;
              const double z = store.params(cfk, neighbours[cfk], tris[f], stats).depthAt(p);
              if (z >= zIn && z < best) best = z, bestFace = f;
              if (z > farthest) farthest = z, farthestFace = f;
            }
            out = best < INFINITY ? bestFace : farthestFace;
          }
          outTri = tris[out];
        }
        const std::uint32_t outCf = cell * kFaces + out;
        const std::uint32_t across = neighbours[outCf];
        const auto& fp = store.params(outCf, across, outTri, stats);
        const double zOut = fp.depthAt(p), sOut = fp.scalarAt(p);
        ++stats.cellSteps;
        ++stats.segments;
        integrator.segment(std::max(0.0, zOut - zIn), sIn, sOut, px, carry);
        if (integrator.done(px)) return resolved;
        if (across == CellAdjacency::kNoCell) break;
        if (--stepLimit == 0) return false;
        cf = across;
        zIn = zOut;
        sIn = sOut;
      }
      // Go on with the pixel's next entry. Every entry is walked: in a valid mesh the walk
      // from one entry crosses no other entry face, and skipping entries by depth would drop
      // a part re-entered at the exit depth (an unwelded seam, where the next part's entry is
      // computed from other vertices and may round a hair in front of the exit).
      ++entry;
    }
    return resolved;
  }

  // Largest square tile of pixels handed to a thread: small enough to balance, big enough
  // that a tile's rays share most of their faces in the thread's store.
  static constexpr int kTileSize = 32;

  typename FaceStore::Config config_;
  const Mesh* mesh_ = nullptr;
  CountingResource* memory_ = nullptr;
  std::unique_ptr<CellAdjacency> adjacency_;
  std::unique_ptr<Frame> frame_;
  std::vector<std::unique_ptr<FaceStore>> stores_;  // one per thread that ran
  std::uint64_t peakTotalBytes_ = 0;
  std::uint64_t peakViewVertexBytes_ = 0, peakOffsetBytes_ = 0, peakEntryBytes_ = 0;
};

}  // namespace umvr
