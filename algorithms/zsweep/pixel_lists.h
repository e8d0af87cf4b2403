// ZSweep's per-pixel intersection lists (Farias, Mitchell, Silva 2000, §2) and the delayed
// compositing that empties them. Each pixel keeps its units in depth order: the first is the
// "front" once compositing has reached it (the start of the next segment), the others are
// pending. A dirty list names the pixels with pending units, so that a flush touches only
// them and never rescans the screen. As in the paper, the segments are composited into the
// frame buffer itself (the float image), with no colour store of its own per pixel.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory_resource>
#include <vector>

#include "../common/integrator.h"
#include "../common/memory.h"
#include "../common/stats.h"
#include "unit_pool.h"

namespace umvr::zsweep {

struct PixelList {
  std::uint32_t head = kNoBlock;  // block of the shallowest unit still held (at its index 0)
  std::uint32_t tail = kNoBlock;  // block of the deepest unit, for the common in-order append
  float tailDepthUp = 0;          // the deepest unit's depth rounded up: appending needs no read
  std::uint16_t length = 0;       // units held (saturates; only for the statistics)
  std::int8_t inside = 0;         // boundary entries minus exits up to and including the front
  std::uint8_t flags = 0;         // kHasFront | kDirty | kDone
};
inline constexpr std::uint8_t kHasFront = 1, kDirty = 2, kDone = 4;

// The least float at or above d (d not NaN): float(d), or the next float up when that rounded
// down. By its bits, not a libm call (it runs once per unit): a finite f steps one unit of
// magnitude away from zero when positive, towards it when negative, and from either zero to
// the least subnormal, as std::nextafter(f, INFINITY) does.
inline float roundUpToFloat(double d) {
  const float f = float(d);
  if (!(double(f) < d)) return f;
  if (f == 0) return std::numeric_limits<float>::denorm_min();
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0 ? bits + 1 : bits - 1);
}

class PixelLists {
 public:
  // Lists, dirty list and unit pool live on memory.named("pixelLists").
  explicit PixelLists(CountingResource& memory);

  // Start a frame of `pixels` pixels (reallocating only when the size changes).
  void begin(std::size_t pixels);

  // Insert a unit into pixel p's list at its depth. Units of equal depth (coplanar faces of
  // zero-volume cells) are ordered by tieRank: the unit that ends a segment comes first and the
  // one that starts the next comes last, so that the segments on either side take their
  // scalars from their own cells' faces whatever order the faces were projected in.
  //
  // The insertion itself waits in a short queue: a unit entering it asks for its pixel's list
  // header, kQueueStage units later (the header arrived) for the tail block the header names,
  // and another kQueueStage units later it is inserted. The cache misses of consecutive units,
  // scattered over the screen, are so waited for together instead of one after the other.
  // Units leave the queue in the order they came, so every list sees its units in the order
  // of the calls; flush() empties the queue first.
  void insert(std::uint32_t p, double depth, double scalar, int kind, unsigned role) {
    __builtin_prefetch(&lists_[p]);
    queue_[queued_ % kQueueLength] = {p, {depth, scalar, std::int8_t(kind), std::uint8_t(role)}};
    if (queued_ >= kQueueStage) {
      const std::uint32_t q = queue_[(queued_ - kQueueStage) % kQueueLength].pixel;
      if (lists_[q].tail != kNoBlock) __builtin_prefetch(&pool_[lists_[q].tail], 1);
      else pool_.prefetchAllocation(0);
    }
    if (++queued_ > 2 * kQueueStage) {
      const Queued& u = queue_[(queued_ - 1 - 2 * kQueueStage) % kQueueLength];
      insertNow(u.pixel, u.entry);
    }
  }

  // Composite, in every dirty pixel, the segments between consecutive units shallower than
  // zFlush, keeping the last of them as the pixel's front. A segment is empty space when the
  // boundary count after its front unit is zero. `rgba` is the frame buffer (pixel p at
  // rgba + 4p, premultiplied, cleared). Returns false when nothing was dirty.
  bool flush(double zFlush, const Integrator& integrator, float* rgba, FrameStats& stats);

  // Pixels that received at least one unit this frame.
  std::uint64_t touchedPixels() const;

  std::uint64_t unitsInserted() const { return unitsInserted_; }
  std::uint32_t maxLength() const { return maxLength_; }
  // The most bytes the lists' units and headers needed at once this frame.
  std::uint64_t peakListBytes() const { return pool_.peakLiveBlocks() * sizeof(UnitBlock) + capacityBytes(lists_); }
  std::uint64_t listBytes() const { return capacityBytes(lists_) + capacityBytes(dirty_) + pool_.bytes(); }

 private:
  // One unit on its way into a block.
  struct Entry {
    double depth, scalar;
    std::int8_t kind;
    std::uint8_t role;
  };

  static void put(UnitBlock& b, int i, const Entry& e) {
    b.depth[i] = e.depth, b.scalar[i] = e.scalar, b.kind[i] = e.kind, b.role[i] = e.role;
  }
  static Entry get(const UnitBlock& b, int i) { return {b.depth[i], b.scalar[i], b.kind[i], b.role[i]}; }
  // Move units [from, to) of b one place on (to < kBlockUnits), or units [from, b.count) to
  // the head (from >= 1). Loops over the block's fixed slots, unrolled: as loops over the units, GCC made
  // them four memmove calls of a few bytes each.
  static void shiftOn(UnitBlock& b, int from, int to) {
#pragma GCC unroll 8
    for (int k = UnitBlock::kBlockUnits - 1; k > 0; --k)
      if (k > from && k <= to) put(b, k, get(b, k - 1));
  }
  static void shiftToHead(UnitBlock& b, int from) {
#pragma GCC unroll 8
    for (int k = 0; k + 1 < UnitBlock::kBlockUnits; ++k)
      if (k + from < b.count) put(b, k, get(b, k + from));
  }
  // Among units of one depth: enders first, then units of flat cells only, then starters.
  static int tieRank(unsigned role) { return (role & kUnitEnds) ? 0 : ((role & kUnitStarts) ? 2 : 1); }
  // Whether unit i of b stays in front of e.
  static bool notAfter(const UnitBlock& b, int i, const Entry& e) {
    return b.depth[i] < e.depth || (b.depth[i] == e.depth && tieRank(b.role[i]) <= tieRank(e.role));
  }
  struct Queued {
    std::uint32_t pixel;
    Entry entry;
  };
  static constexpr std::uint64_t kQueueStage = 8, kQueueLength = 2 * kQueueStage + 1;

  void insertNow(std::uint32_t p, const Entry& e) {
    PixelList& l = lists_[p];
    if (l.flags & kDone) return;
    ++unitsInserted_;
    if (l.head == kNoBlock) {
      l.head = l.tail = pool_.allocate();
      put(pool_[l.tail], 0, e);
      pool_[l.tail].count = 1;
      l.tailDepthUp = roundUpToFloat(e.depth);
    } else if (UnitBlock& t = pool_[l.tail]; double(l.tailDepthUp) < e.depth || notAfter(t, t.count - 1, e)) {
      if (t.count < UnitBlock::kBlockUnits) {
        put(t, t.count++, e);
      } else {
        const std::uint32_t id = pool_.allocate();
        t.next = id;
        l.tail = id;
        put(pool_[id], 0, e);
        pool_[id].count = 1;
      }
      l.tailDepthUp = roundUpToFloat(e.depth);
    } else {
      insertBeforeTail(l, e);
    }
    if (l.length != 0xffff) ++l.length;
    if (l.length > maxLength_) maxLength_ = l.length;
    if (!(l.flags & kDirty)) {
      l.flags |= kDirty;
      dirty_.push_back(p);
    }
  }
  // Insert every unit still queued.
  void drain();

  // Insert e where it belongs in a list whose deepest unit does not stay in front of it,
  // shifting the deeper units one place on (a full block passes its last unit to the next).
  void insertBeforeTail(PixelList& l, Entry e);
  std::pmr::vector<PixelList> lists_;
  std::pmr::vector<std::uint32_t> dirty_;  // reserved to the pixel count: never reallocates
  UnitPool pool_;
  std::uint64_t unitsInserted_ = 0;
  std::uint32_t maxLength_ = 0;
  Queued queue_[kQueueLength];
  std::uint64_t queued_ = 0;  // units ever queued this frame; the last 2 * kQueueStage wait
};

}  // namespace umvr::zsweep
