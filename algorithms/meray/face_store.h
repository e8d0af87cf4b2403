// ME-Ray's face store (Pina, Bentes, Farias 2007): a face's parameters are created the first
// time a ray (or the projection of a visible face) needs them and kept for the whole frame,
// so each face is computed at most once per frame and only faces that some ray reaches cost
// memory.
//
//   faceStore  FaceParams<double> per created face, in       48 B per face hit this frame,
//              blocks of 4096 faces (192 KiB), plus a table   + at most one part-filled block
//              of block pointers sized for the worst case     + 8 B per 4096 cell triangles
//   faceSlots  uint32 per cell triangle: index in faceStore  16 B/tet, 48 B/hex (per frame)
//              or kNoFace; both cells sharing a face get the
//              slot when it is created, so lookups are O(1)
//
// Blocks rather than one growing array: a doubling array would hold its old and new copy at
// once (up to 3x the faces' bytes at the peak) and waste up to half its capacity, which would
// say more about std::vector than about ME-Ray. Blocks are kept between frames.
//
// Threads: by default each thread has its own store (ray_caster.h). With --option
// store=shared one store serves every thread: a slot is claimed by compare-and-swap (kNoFace ->
// kBusy), the claimant computes the face into the next index and publishes it with a release
// store; a thread that finds a slot busy computes the face for its own ray without storing it.
// Blocks are added under a mutex (once per 4096 faces); the block table never moves.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory_resource>
#include <mutex>
#include <string_view>
#include <vector>

#include "../common/memory.h"
#include "../common/options.h"
#include "../common/stats.h"
#include "cell_adjacency.h"
#include "discard_resize.h"
#include "face_context.h"

namespace umvr {

class MeRayFaceStore {
 public:
  static constexpr std::string_view kAlgorithm = "meray";
  static constexpr bool kHasStatistics = false;  // facesCreated is all it counts, in every frame
  static constexpr std::uint32_t kNoFace = 0xffffffffu;
  static constexpr std::uint32_t kBlockShift = 12;
  static constexpr std::uint32_t kBlockFaces = 1u << kBlockShift;
  static constexpr std::uint64_t kBlockBytes = kBlockFaces * sizeof(FaceParams<double>);
  struct Config {
    bool shared = false;  // one store for every thread (store=shared) instead of one per thread
  };
  static Config takeOptions(Options& options) {
    return {options.take("store", "thread", {"thread", "shared"}) == "shared"};
  }
  static bool sharedByThreads(const Config& config) { return config.shared; }

  MeRayFaceStore(CountingResource& memory, Config)
      : slots_(memory.named("faceSlots")), faceMemory_(memory.named("faceStore")), blocks_(faceMemory_) {}
  MeRayFaceStore(const MeRayFaceStore&) = delete;
  MeRayFaceStore& operator=(const MeRayFaceStore&) = delete;
  ~MeRayFaceStore() {
    for (FaceParams<double>* b : blocks_) faceMemory_->deallocate(b, kBlockBytes, alignof(FaceParams<double>));
  }

  void beginFrame(const FaceContext& ctx, std::size_t cellFaces, bool /*statistics*/) {
    ctx_ = ctx;
    concurrent_ = false;
    resizeDiscarding(slots_, cellFaces);
    std::fill(slots_.begin(), slots_.end(), kNoFace);
    // The block table never grows during a frame: at most one face per cell triangle.
    const std::size_t maxBlocks = (cellFaces + kBlockFaces - 1) / kBlockFaces;
    if (blocks_.capacity() < maxBlocks) {
      std::pmr::vector<FaceParams<double>*> table(faceMemory_);
      table.reserve(maxBlocks);
      table.assign(blocks_.begin(), blocks_.end());
      blocks_.clear();
      blocks_.shrink_to_fit();
      blocks_.swap(table);
    }
    size_.store(0, std::memory_order_relaxed);
    blocksReady_.store(blocks_.size(), std::memory_order_relaxed);
    peakSlotBytes_ = std::max(peakSlotBytes_, capacityBytes(slots_));
  }

  // The parameters of triangle `tri` of cell-face `cellFace`; `across` is the matching
  // cell-face of the neighbour (CellAdjacency::kNoCell on the boundary).
  const FaceParams<double>& params(std::uint32_t cellFace, std::uint32_t across, const Tri& tri, FrameStats& stats) {
    if (concurrent_) return paramsShared(cellFace, across, tri, stats);
    const std::uint32_t slot = slots_[cellFace];
    if (slot != kNoFace) [[likely]]
      return blocks_[slot >> kBlockShift][slot & (kBlockFaces - 1)];
    return create(cellFace, across, tri, stats);
  }

  // Several threads call params() at once from now on (a shared store's parallel part).
  void setConcurrent(bool concurrent) { concurrent_ = concurrent; }

  void endFrame(FrameStats& stats) {
    const std::size_t n = size_.load(std::memory_order_relaxed);
    stats.addHistogram(1, n);
    stats.extra["faceStoreSize"] += double(n);
  }

  std::uint64_t faceBytes() const { return blocks_.size() * kBlockBytes + capacityBytes(blocks_); }
  std::uint64_t bytes() const { return capacityBytes(slots_) + faceBytes(); }
  // Nothing is freed during a frame, so the frame's peak is where it ends.
  std::uint64_t framePeakBytes() const { return bytes(); }
  std::uint64_t statisticsPeakBytes() const { return 0; }
  void addMemory(std::vector<MemoryEntry>& out) const {
    out.push_back({"faceSlots", Lifetime::PerFrame, capacityBytes(slots_), peakSlotBytes_});
    out.push_back({"faceStore", Lifetime::PerFrame, faceBytes(), faceBytes()});
  }

 private:
  static constexpr std::uint32_t kBusy = kNoFace - 1;  // a thread is creating the face

  const FaceParams<double>& create(std::uint32_t cellFace, std::uint32_t across, const Tri& tri, FrameStats& stats) {
    const std::uint32_t slot = std::uint32_t(size_.load(std::memory_order_relaxed));
    size_.store(slot + 1, std::memory_order_relaxed);
    const std::uint32_t block = slot >> kBlockShift;
    if (block == blocks_.size())
      blocks_.push_back(static_cast<FaceParams<double>*>(faceMemory_->allocate(kBlockBytes, alignof(FaceParams<double>))));
    FaceParams<double>& face = blocks_[block][slot & (kBlockFaces - 1)];
    face = computeFaceParams(tri, ctx_);
    slots_[cellFace] = slot;
    if (across != CellAdjacency::kNoCell) slots_[across] = slot;
    ++stats.facesCreated;
    return face;
  }

  const FaceParams<double>& paramsShared(std::uint32_t cellFace, std::uint32_t across, const Tri& tri,
                                         FrameStats& stats) {
    std::atomic_ref<std::uint32_t> slot(slots_[cellFace]);
    std::uint32_t s = slot.load(std::memory_order_acquire);
    if (s < kBusy) [[likely]]
      return blocks_[s >> kBlockShift][s & (kBlockFaces - 1)];
    if (s == kNoFace && slot.compare_exchange_strong(s, kBusy, std::memory_order_acq_rel)) {
      const std::uint32_t at = std::uint32_t(size_.fetch_add(1, std::memory_order_relaxed));
      const std::uint32_t block = at >> kBlockShift;
      if (block >= blocksReady_.load(std::memory_order_acquire)) {
        // The table was reserved for the worst case, so push_back never moves the pointers
        // other threads read; blocksReady_ publishes the new ones.
        const std::lock_guard<std::mutex> guard(blockLock_);
        while (block >= blocks_.size())
          blocks_.push_back(static_cast<FaceParams<double>*>(faceMemory_->allocate(kBlockBytes, alignof(FaceParams<double>))));
        blocksReady_.store(blocks_.size(), std::memory_order_release);
      }
      FaceParams<double>& face = blocks_[block][at & (kBlockFaces - 1)];
      face = computeFaceParams(tri, ctx_);
      slot.store(at, std::memory_order_release);
      if (across != CellAdjacency::kNoCell) {
        std::uint32_t none = kNoFace;  // the other side may be claimed already: then it keeps its own
        std::atomic_ref<std::uint32_t>(slots_[across]).compare_exchange_strong(none, at, std::memory_order_release,
                                                                              std::memory_order_relaxed);
      }
      ++stats.facesCreated;
      return face;
    }
    s = slot.load(std::memory_order_acquire);
    if (s < kBusy) return blocks_[s >> kBlockShift][s & (kBlockFaces - 1)];
    // Another thread is creating this face: compute it for this ray (the same bits).
    thread_local FaceParams<double> scratch;
    scratch = computeFaceParams(tri, ctx_);
    stats.extra["facesComputedAgain"] += 1;
    return scratch;
  }

  FaceContext ctx_;
  bool concurrent_ = false;
  std::mutex blockLock_;
  std::pmr::vector<std::uint32_t> slots_;
  std::pmr::memory_resource* faceMemory_;
  std::pmr::vector<FaceParams<double>*> blocks_;  // blocks in use or kept from earlier frames
  std::atomic<std::size_t> size_{0};              // faces created this frame
  std::atomic<std::size_t> blocksReady_{0};       // blocks other threads may index (shared store)
  std::uint64_t peakSlotBytes_ = 0;
};

}  // namespace umvr
