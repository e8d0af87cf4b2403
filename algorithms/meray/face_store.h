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
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory_resource>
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
  static constexpr std::uint32_t kNoFace = 0xffffffffu;
  static constexpr std::uint32_t kBlockShift = 12;
  static constexpr std::uint32_t kBlockFaces = 1u << kBlockShift;
  static constexpr std::uint64_t kBlockBytes = kBlockFaces * sizeof(FaceParams<double>);
  struct Config {};
  static Config takeOptions(Options&) { return {}; }

  MeRayFaceStore(CountingResource& memory, Config)
      : slots_(memory.named("faceSlots")), faceMemory_(memory.named("faceStore")), blocks_(faceMemory_) {}
  MeRayFaceStore(const MeRayFaceStore&) = delete;
  MeRayFaceStore& operator=(const MeRayFaceStore&) = delete;
  ~MeRayFaceStore() {
    for (FaceParams<double>* b : blocks_) faceMemory_->deallocate(b, kBlockBytes, alignof(FaceParams<double>));
  }

  void beginFrame(const FaceContext& ctx, std::size_t cellFaces) {
    ctx_ = ctx;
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
    size_ = 0;
    peakSlotBytes_ = std::max(peakSlotBytes_, capacityBytes(slots_));
  }

  // The parameters of triangle `tri` of cell-face `cellFace`; `across` is the matching
  // cell-face of the neighbour (CellAdjacency::kNoCell on the boundary).
  const FaceParams<double>& params(std::uint32_t cellFace, std::uint32_t across, const Tri& tri, FrameStats& stats) {
    const std::uint32_t slot = slots_[cellFace];
    if (slot != kNoFace) [[likely]]
      return blocks_[slot >> kBlockShift][slot & (kBlockFaces - 1)];
    return create(cellFace, across, tri, stats);
  }

  void endFrame(FrameStats& stats) {
    stats.addHistogram(1, size_);
    stats.extra["faceStoreSize"] += double(size_);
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
  const FaceParams<double>& create(std::uint32_t cellFace, std::uint32_t across, const Tri& tri, FrameStats& stats) {
    const std::uint32_t slot = std::uint32_t(size_++);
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

  FaceContext ctx_;
  std::pmr::vector<std::uint32_t> slots_;
  std::pmr::memory_resource* faceMemory_;
  std::pmr::vector<FaceParams<double>*> blocks_;  // blocks in use or kept from earlier frames
  std::size_t size_ = 0;                          // faces created this frame
  std::uint64_t peakSlotBytes_ = 0;
};

}  // namespace umvr
