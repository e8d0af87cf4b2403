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
  queued_ = 0;
  unitsInserted_ = 0;
  maxLength_ = 0;
}

void PixelLists::insertBeforeTail(PixelList& l, Entry e) {
  // Find the first unit that does not stay in front of e; the front, once compositing has
  // passed it, is never one (its depth is below the sweep depth, which e's is not).
  std::uint32_t b = l.head;
  int i = (l.flags & kHasFront) ? 1 : 0;
  for (;;) {
    const UnitBlock& block = pool_[b];
    while (i < block.count && notAfter(block, i, e)) ++i;
    if (i < block.count || block.next == kNoBlock) break;
    b = block.next;
    i = 0;
  }
  // Put it there and shift the deeper units one place on.
  for (;;) {
    UnitBlock& block = pool_[b];
    const bool last = block.next == kNoBlock;
    if (block.count < UnitBlock::kBlockUnits) {
      shiftOn(block, i, block.count);
      put(block, i, e);
      if (last && i == block.count) l.tailDepthUp = roundUpToFloat(e.depth);
      ++block.count;
      return;
    }
    const Entry out = get(block, UnitBlock::kBlockUnits - 1);
    shiftOn(block, i, UnitBlock::kBlockUnits - 1);
    put(block, i, e);
    e = out;
    if (last) {
      const std::uint32_t id = pool_.allocate();
      pool_[b].next = id;
      l.tail = id;
      b = id;
    } else {
      b = block.next;
    }
    i = 0;
  }
}

void PixelLists::drain() {
  for (std::uint64_t k = queued_ > 2 * kQueueStage ? queued_ - 2 * kQueueStage : 0; k < queued_; ++k) {
    const Queued& u = queue_[k % kQueueLength];
    insertNow(u.pixel, u.entry);
  }
  queued_ = 0;
}

bool PixelLists::flush(double zFlush, const Integrator& integrator, float* rgba, FrameStats& stats) {
  drain();
  if (dirty_.empty()) return false;
  std::size_t keep = 0;
  std::uint64_t segments = 0;
  const std::size_t count = dirty_.size();
  for (std::size_t k = 0; k < count; ++k) {
    // The pixels are scattered over the screen: fetch headers and first blocks ahead, and the
    // second block of a pixel whose first one was asked for four pixels ago.
    if (k + 16 < count) __builtin_prefetch(&lists_[dirty_[k + 16]]);
    if (k + 8 < count) {
      const std::uint32_t ahead = dirty_[k + 8];
      __builtin_prefetch(rgba + 4 * std::size_t(ahead));
      if (lists_[ahead].head != kNoBlock) __builtin_prefetch(&pool_[lists_[ahead].head]);
    }
    if (k + 4 < count) {
      const std::uint32_t head = lists_[dirty_[k + 4]].head;
      if (head != kNoBlock && pool_[head].next != kNoBlock) __builtin_prefetch(&pool_[pool_[head].next]);
    }
    const std::uint32_t p = dirty_[k];
    PixelList& l = lists_[p];
    // The front: the first unit of the head block.
    std::uint32_t frontBlock = l.head;
    UnitBlock* fb = &pool_[frontBlock];
    int fi = 0;
    if (!(l.flags & kHasFront)) {
      // The first unit only opens a segment.
      if (!(fb->depth[0] < zFlush)) {
        dirty_[keep++] = p;
        continue;
      }
      l.inside = std::int8_t(l.inside + fb->kind[0]);
      l.flags |= kHasFront;
    }
    float* out = rgba + 4 * std::size_t(p);
    Rgba px{out[0], out[1], out[2], out[3]};
    SegmentCarry carry;  // within this flush; a pixel's next flush samples its front afresh
    for (;;) {
      // The unit behind the front.
      std::uint32_t nextBlock = frontBlock;
      UnitBlock* nb = fb;
      int ni = fi + 1;
      if (ni == fb->count) {
        if (fb->next == kNoBlock) break;
        nextBlock = fb->next;
        nb = &pool_[nextBlock];
        ni = 0;
      }
      if (!(nb->depth[ni] < zFlush)) break;
      // Passing, at one depth, from the face that starts a segment to faces of flat cells
      // only: the segment that follows still starts with the starting face's scalar.
      if (nb->depth[ni] == fb->depth[fi] && (fb->role[fi] & kUnitStarts) && !(nb->role[ni] & kUnitStarts)) {
        nb->scalar[ni] = fb->scalar[fi];
        nb->role[ni] |= kUnitStarts;
      }
      if (l.inside > 0) {
        integrator.segment(std::max(0.0, nb->depth[ni] - fb->depth[fi]), fb->scalar[fi], nb->scalar[ni], px, carry);
        ++segments;
      }
      l.inside = std::int8_t(l.inside + nb->kind[ni]);
      --l.length;
      // A block is given back when the front leaves it (nothing is allocated during a flush,
      // so the block is still intact until then).
      if (nextBlock != frontBlock) pool_.release(frontBlock);
      frontBlock = nextBlock, fb = nb, fi = ni;
    }
    // Move the front to the head of its block.
    if (fi > 0) {
      shiftToHead(*fb, fi);
      fb->count = std::uint8_t(fb->count - fi);
    }
    l.head = frontBlock;
    out[0] = float(px.r), out[1] = float(px.g), out[2] = float(px.b), out[3] = float(px.a);
    if (integrator.done(px)) {
      // Early ray termination: drop the pixel's units and ignore the ones still to come.
      for (std::uint32_t b = frontBlock; b != kNoBlock;) {
        const std::uint32_t n = pool_[b].next;
        pool_.release(b);
        b = n;
      }
      l.head = l.tail = kNoBlock;
      l.length = 0;
      l.flags = std::uint8_t((l.flags | kDone) & ~kDirty);
    } else if (fb->count > 1 || fb->next != kNoBlock) {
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
