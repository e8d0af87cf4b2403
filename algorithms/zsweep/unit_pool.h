// The memory pool of ZSweep's intersection units (the paper's own allocator for pixel-list
// entries): fixed-size chunks taken from the CountingResource and never returned during a
// frame, and a stack of free unit ids recycling the units that compositing has consumed.
// The stack (4 B per unit, stored in each chunk after its units) replaces an intrusive free
// list, whose pop would wait on a cache miss in a cold, long-freed unit. Units are named by
// 32-bit indices, so the lists cost 4 bytes per link and survive chunk allocation.
#pragma once
#include <cstdint>
#include <memory_resource>
#include <vector>

namespace umvr::zsweep {

// One intersection of a pixel ray with a projected face.
struct Unit {
  double depth;        // along the view direction
  double scalar;       // interpolated on the face
  std::uint32_t next;  // next unit of the same pixel, deeper (kNoUnit at the tail)
  std::int16_t kind;   // +1 boundary entry, -1 boundary exit, 0 interior face
  std::uint16_t role;  // kUnitEnds | kUnitStarts: see below
};

// The ray leaves a cell of positive volume at this unit (the unit ends that cell's segment),
// and enters one (it starts a segment). A face between a flat cell and nothing or another
// flat cell has neither role: its scalar never bounds a segment of positive length.
inline constexpr std::uint16_t kUnitEnds = 1, kUnitStarts = 2;
static_assert(sizeof(Unit) == 24, "the role shares the kind's former 4 bytes");

inline constexpr std::uint32_t kNoUnit = 0xffffffffu;

class UnitPool {
 public:
  static constexpr int kChunkShift = 14;  // 16384 units (384 KiB) per chunk
  static constexpr std::uint32_t kChunkUnits = 1u << kChunkShift;

  explicit UnitPool(std::pmr::memory_resource* resource) : resource_(resource), chunks_(resource) {}
  ~UnitPool() { releaseChunks(); }
  UnitPool(const UnitPool&) = delete;
  UnitPool& operator=(const UnitPool&) = delete;

  Unit& operator[](std::uint32_t id) { return chunks_[id >> kChunkShift][id & (kChunkUnits - 1)]; }
  const Unit& operator[](std::uint32_t id) const { return chunks_[id >> kChunkShift][id & (kChunkUnits - 1)]; }

  std::uint32_t allocate() {
    std::uint32_t id;
    if (freeCount_ != 0) {
      --freeCount_;
      id = freeSlot(freeCount_);
    } else {
      if (fresh_ == std::uint64_t(chunks_.size()) * kChunkUnits) addChunk();
      id = std::uint32_t(fresh_++);
    }
    if (++live_ > peakLive_) peakLive_ = live_;
    return id;
  }
  void release(std::uint32_t id) {
    freeSlot(freeCount_++) = id;
    --live_;
  }
  // Forget every unit (end of frame); the chunks stay for the next frame.
  void reset() {
    freeCount_ = 0;
    fresh_ = 0;
    live_ = 0;
    peakLive_ = 0;
  }

  std::uint64_t liveUnits() const { return live_; }
  std::uint64_t peakLiveUnits() const { return peakLive_; }
  std::uint64_t bytes() const {
    return std::uint64_t(chunks_.size()) * kChunkBytes + std::uint64_t(chunks_.capacity()) * sizeof(Unit*);
  }
  static constexpr std::size_t kChunkBytes = kChunkUnits * (sizeof(Unit) + sizeof(std::uint32_t));

 private:
  // Slot k of the free stack lives in chunk k / kChunkUnits, after its units: there are never
  // more free units than units.
  std::uint32_t& freeSlot(std::uint64_t k) {
    return reinterpret_cast<std::uint32_t*>(chunks_[k >> kChunkShift] + kChunkUnits)[k & (kChunkUnits - 1)];
  }
  void addChunk();
  void releaseChunks();

  std::pmr::memory_resource* resource_;
  std::pmr::vector<Unit*> chunks_;
  std::uint64_t freeCount_ = 0;  // ids on the free stack
  std::uint64_t fresh_ = 0;  // units ever handed out from the chunks this frame
  std::uint64_t live_ = 0, peakLive_ = 0;
};

}  // namespace umvr::zsweep
