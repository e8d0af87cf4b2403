// ZSweep's per-pixel intersection lists (Farias, Mitchell, Silva 2000, §2) and the delayed
// compositing that empties them. Each pixel keeps its units in depth order: the first is the
// "front" once compositing has reached it (the start of the next segment), the others are
// pending. A dirty list names the pixels with pending units, so that a flush touches only
// them and never rescans the screen. As in the paper, the segments are composited into the
// frame buffer itself (the float image), with no colour store of its own per pixel.
#pragma once
#include <cmath>
#include <cstdint>
#include <memory_resource>
#include <vector>

#include "../common/integrator.h"
#include "../common/memory.h"
#include "../common/stats.h"
#include "unit_pool.h"

namespace umvr::zsweep {

struct PixelList {
  std::uint32_t head = kNoUnit;  // shallowest unit still held
  std::uint32_t tail = kNoUnit;  // deepest unit, for the common in-order append
  float tailDepthUp = 0;         // the tail's depth rounded up: appending needs no unit read
  std::uint16_t length = 0;      // units held (saturates; only for the statistics)
  std::int8_t inside = 0;        // boundary entries minus exits up to and including the front
  std::uint8_t flags = 0;        // kHasFront | kDirty | kDone
};
inline constexpr std::uint8_t kHasFront = 1, kDirty = 2, kDone = 4;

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
  void insert(std::uint32_t p, double depth, double scalar, std::int16_t kind, std::uint16_t role) {
    PixelList& l = lists_[p];
    if (l.flags & kDone) return;
    const std::uint32_t id = pool_.allocate();
    Unit& u = pool_[id];
    u = {depth, scalar, kNoUnit, kind, role};
    ++unitsInserted_;
    auto notAfter = [&](const Unit& x) {
      return x.depth < depth || (x.depth == depth && tieRank(x.role) <= tieRank(role));
    };
    if (l.head == kNoUnit) {
      l.head = l.tail = id;
      l.tailDepthUp = roundUp(depth);
    } else if (double(l.tailDepthUp) < depth || notAfter(pool_[l.tail])) {
      pool_[l.tail].next = id;
      l.tail = id;
      l.tailDepthUp = roundUp(depth);
    } else {
      // Walk from the front; a unit never goes before a front that compositing has passed
      // (its depth is at least the sweep depth, which the front's is not).
      std::uint32_t prev = kNoUnit, cur = l.head;
      if (l.flags & kHasFront) prev = cur, cur = pool_[cur].next;
      while (cur != kNoUnit && notAfter(pool_[cur])) prev = cur, cur = pool_[cur].next;
      u.next = cur;
      if (prev == kNoUnit) l.head = id;
      else pool_[prev].next = id;
      if (cur == kNoUnit) l.tail = id, l.tailDepthUp = roundUp(depth);
    }
    if (l.length != 0xffff) ++l.length;
    if (l.length > maxLength_) maxLength_ = l.length;
    if (!(l.flags & kDirty)) {
      l.flags |= kDirty;
      dirty_.push_back(p);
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
  std::uint64_t peakListBytes() const { return pool_.peakLiveUnits() * sizeof(Unit) + capacityBytes(lists_); }
  std::uint64_t listBytes() const { return capacityBytes(lists_) + capacityBytes(dirty_) + pool_.bytes(); }

 private:
  // Among units of one depth: enders first, then units of flat cells only, then starters.
  static int tieRank(std::uint16_t role) { return (role & kUnitEnds) ? 0 : ((role & kUnitStarts) ? 2 : 1); }
  static float roundUp(double d) {
    float f = float(d);
    return double(f) < d ? std::nextafter(f, INFINITY) : f;
  }

  std::pmr::vector<PixelList> lists_;
  std::pmr::vector<std::uint32_t> dirty_;  // reserved to the pixel count: never reallocates
  UnitPool pool_;
  std::uint64_t unitsInserted_ = 0;
  std::uint32_t maxLength_ = 0;
};

}  // namespace umvr::zsweep
