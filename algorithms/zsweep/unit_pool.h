// The memory pool of ZSweep's intersection units (the paper's own allocator for pixel-list
// entries). A pixel's units are kept in depth order in a chain of unit blocks: each block is
// two cache lines (128 B; adjacent-line prefetchers fetch them as a pair) holding up to six
// units and the id of the next block, so that the units a pixel holds between two flushes are
// read and written a block at a time instead of one cache miss per unit. (Blocks of three
// units in one 64-byte line were measured too: 3 % more heap than one entry per unit, against
// 24 % for six, and 1.6× the time of six at Blunt 2048²; README.md, Speed.) Blocks come in fixed-size chunks
// from the CountingResource, are never returned during a frame, and are recycled through a
// stack of free block ids (4 B per block, stored in each chunk after its blocks), which also
// spares a pop the wait on a cold, long-freed block that an intrusive free list would have.
#pragma once
#include <cstdint>
#include <memory_resource>
#include <vector>

namespace umvr::zsweep {

// The ray leaves a cell of positive volume at this unit (the unit ends that cell's segment),
// and enters one (it starts a segment). A face between a flat cell and nothing or another
// flat cell has neither role: its scalar never bounds a segment of positive length.
inline constexpr std::uint8_t kUnitEnds = 1, kUnitStarts = 2;

inline constexpr std::uint32_t kNoBlock = 0xffffffffu;

// Up to kBlockUnits intersections of one pixel ray with projected faces, in depth order, as
// parallel arrays (the doubles first, so that each is aligned).
struct alignas(128) UnitBlock {
  static constexpr int kBlockUnits = 6;
  double depth[kBlockUnits];   // along the view direction
  double scalar[kBlockUnits];  // interpolated on the face
  std::uint32_t next;          // next block of the same pixel, deeper (kNoBlock at the tail)
  std::int8_t kind[kBlockUnits];  // +1 boundary entry, -1 boundary exit, 0 interior face
  std::uint8_t role[kBlockUnits];  // kUnitEnds | kUnitStarts
  std::uint8_t count;          // units held, at [0, count)
};
static_assert(sizeof(UnitBlock) == 128, "a unit block is two whole cache lines");

class UnitPool {
 public:
  static constexpr int kChunkShift = 13;  // 8192 blocks (1 MiB) per chunk
  static constexpr std::uint32_t kChunkBlocks = 1u << kChunkShift;

  explicit UnitPool(std::pmr::memory_resource* resource) : resource_(resource), chunks_(resource) {}
  ~UnitPool() { releaseChunks(); }
  UnitPool(const UnitPool&) = delete;
  UnitPool& operator=(const UnitPool&) = delete;

  UnitBlock& operator[](std::uint32_t id) { return chunks_[id >> kChunkShift][id & (kChunkBlocks - 1)]; }
  const UnitBlock& operator[](std::uint32_t id) const { return chunks_[id >> kChunkShift][id & (kChunkBlocks - 1)]; }

  // An empty block (count 0, no next).
  std::uint32_t allocate() {
    std::uint32_t id;
    if (freeCount_ != 0) {
      --freeCount_;
      id = freeSlot(freeCount_);
    } else {
      if (fresh_ == std::uint64_t(chunks_.size()) * kChunkBlocks) addChunk();
      id = std::uint32_t(fresh_++);
    }
    if (++live_ > peakLive_) peakLive_ = live_;
    UnitBlock& b = (*this)[id];
    b.count = 0;
    b.next = kNoBlock;
    return id;
  }
  // Ask for the block that allocate() will return `ahead` calls from now (if it is a recycled
  // one: fresh blocks are handed out in memory order, which the hardware prefetcher follows).
  void prefetchAllocation(std::uint64_t ahead) {
    if (freeCount_ > ahead) __builtin_prefetch(&(*this)[freeSlot(freeCount_ - 1 - ahead)], 1);
  }
  void release(std::uint32_t id) {
    freeSlot(freeCount_++) = id;
    --live_;
  }
  // Forget every block (end of frame); the chunks stay for the next frame.
  void reset() {
    freeCount_ = 0;
    fresh_ = 0;
    live_ = 0;
    peakLive_ = 0;
  }

  std::uint64_t liveBlocks() const { return live_; }
  std::uint64_t peakLiveBlocks() const { return peakLive_; }
  std::uint64_t bytes() const {
    return std::uint64_t(chunks_.size()) * kChunkBytes + std::uint64_t(chunks_.capacity()) * sizeof(UnitBlock*);
  }
  static constexpr std::size_t kChunkBytes = kChunkBlocks * (sizeof(UnitBlock) + sizeof(std::uint32_t));

 private:
  // Slot k of the free stack lives in chunk k / kChunkBlocks, after its blocks: there are never
  // more free blocks than blocks.
  std::uint32_t& freeSlot(std::uint64_t k) {
    return reinterpret_cast<std::uint32_t*>(chunks_[k >> kChunkShift] + kChunkBlocks)[k & (kChunkBlocks - 1)];
  }
  void addChunk();
  void releaseChunks();

  std::pmr::memory_resource* resource_;
  std::pmr::vector<UnitBlock*> chunks_;
  std::uint64_t freeCount_ = 0;  // ids on the free stack
  std::uint64_t fresh_ = 0;  // blocks ever handed out from the chunks this frame
  std::uint64_t live_ = 0, peakLive_ = 0;
};

}  // namespace umvr::zsweep
