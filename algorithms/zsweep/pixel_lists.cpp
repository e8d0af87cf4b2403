#include "pixel_lists.h"

#include <algorithm>

namespace umvr::zsweep {

PixelLists::PixelLists(CountingResource& memory)
    : lists_(memory.named("pixelLists")),
      dirty_(memory.named("pixelLists")),
      pool_(memory.named("pixelLists")) {}

void PixelLists::begin(std::size_t pixels) {
  if (lists_.size() != pixels) {
    // Free the old arrays before allocating the new ones, so that the peak is one frame's.
    lists_.clear();
    dirty_.clear();
    lists_.shrink_to_fit();
    dirty_.shrink_to_fit();
    lists_.resize(pixels);
    dirty_.reserve(pixels);
  } else {
    std::fill(lists_.begin(), lists_.end(), PixelList{});
  }
  dirty_.clear();
  pool_.reset();
  unitsInserted_ = 0;
  maxLength_ = 0;
}

bool PixelLists::flush(double zFlush, const Integrator& integrator, float* rgba, FrameStats& stats) {
  if (dirty_.empty()) return false;
  std::size_t keep = 0;
  std::uint64_t segments = 0;
  const std::size_t count = dirty_.size();
  for (std::size_t k = 0; k < count; ++k) {
    // The pixels are scattered over the screen: fetch headers and first units ahead.
    if (k + 16 < count) __builtin_prefetch(&lists_[dirty_[k + 16]]);
    if (k + 8 < count) {
      const std::uint32_t ahead = dirty_[k + 8];
      __builtin_prefetch(rgba + 4 * std::size_t(ahead));
      if (lists_[ahead].head != kNoUnit) __builtin_prefetch(&pool_[lists_[ahead].head]);
    }
    const std::uint32_t p = dirty_[k];
    PixelList& l = lists_[p];
    std::uint32_t front = l.head;
    if (!(l.flags & kHasFront)) {
      // The first unit only opens a segment.
      const Unit& first = pool_[front];
      if (!(first.depth < zFlush)) {
        dirty_[keep++] = p;
        continue;
      }
      l.inside = std::int8_t(l.inside + first.kind);
      l.flags |= kHasFront;
    }
    float* out = rgba + 4 * std::size_t(p);
    Rgba px{out[0], out[1], out[2], out[3]};
    SegmentCarry carry;  // within this flush; a pixel's next flush samples its front afresh
    for (;;) {
      const Unit& f = pool_[front];
      const std::uint32_t n = f.next;
      if (n == kNoUnit) break;
      Unit& b = pool_[n];
      if (!(b.depth < zFlush)) break;
      // Passing, at one depth, from the face that starts a segment to faces of flat cells
      // only: the segment that follows still starts with the starting face's scalar.
      if (b.depth == f.depth && (f.role & kUnitStarts) && !(b.role & kUnitStarts)) {
        b.scalar = f.scalar;
        b.role |= kUnitStarts;
      }
      if (l.inside > 0) {
        integrator.segment(std::max(0.0, b.depth - f.depth), f.scalar, b.scalar, px, carry);
        ++segments;
      }
      l.inside = std::int8_t(l.inside + b.kind);
      pool_.release(front);
      --l.length;
      front = n;
    }
    l.head = front;
    out[0] = float(px.r), out[1] = float(px.g), out[2] = float(px.b), out[3] = float(px.a);
    if (integrator.done(px)) {
      // Early ray termination: drop the pixel's units and ignore the ones still to come.
      for (std::uint32_t u = front; u != kNoUnit;) {
        const std::uint32_t n = pool_[u].next;
        pool_.release(u);
        u = n;
      }
      l.head = l.tail = kNoUnit;
      l.length = 0;
      l.flags = std::uint8_t((l.flags | kDone) & ~kDirty);
    } else if (pool_[front].next != kNoUnit) {
      dirty_[keep++] = p;
    } else {
      l.flags &= std::uint8_t(~kDirty);
    }
  }
  dirty_.resize(keep);
  stats.segments += segments;
  stats.cellSteps += segments;
  return true;
}

std::uint64_t PixelLists::touchedPixels() const {
  std::uint64_t n = 0;
  for (const PixelList& l : lists_) n += (l.flags & (kHasFront | kDone)) != 0;
  return n;
}

}  // namespace umvr::zsweep
