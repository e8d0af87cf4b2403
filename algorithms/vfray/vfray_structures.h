// VF-Ray's small per-frame records and the bookkeeping that lets memory() report exactly
// what the CountingResource saw, growth transients included.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory_resource>
#include <tuple>
#include <vector>

#include "../common/face_params.h"
#include "../common/integrator.h"
#include "../common/memory.h"

namespace umvr::vfray {

// A face slot that points nowhere (faceSlots are initialised to it).
inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

// One entry of computedFaces: the face's depth and scalar planes in view space and the cell
// on its far side. `owner` is the slot key (cell · facesPerCell + local face) that points
// here: a slot is valid exactly when it indexes below computedFaces' size and the record
// there names it back, so clearing computedFaces (size = 0) invalidates every slot at once
// without touching the cells.
template <class Real>
struct ComputedFace {
  FaceParams<Real> params;
  std::uint32_t neighbour;  // UseSet::kNoCell on the boundary
  std::uint32_t owner;
};

// One entry's contribution to a pixel: the walk from a visible face to a boundary exit.
template <class Real>
struct Piece {
  Rgba rgba;  // premultiplied, composited front to back from transparent
  Real zIn, zOut;
};

// A deferred pixel's piece, kept in the overflow store (pixelPieces) until the frame ends.
template <class Real>
struct StoredPiece {
  std::uint32_t pixel;
  Real zIn;
  Rgba rgba;
};

// Visible boundary face with its two sort keys: the depth of its nearest vertex (the paper's
// order, faceOrder=depth) and the screen-order key of the pixel under its centroid (the
// default, screen_order.h). 16 B in the double build, as with the depth alone (padding); 12 B
// in the float build (8 B with the depth alone).
template <class Real>
struct VisibleFace {
  Real depth;
  std::uint32_t key;     // cell · facesPerCell + local face
  std::uint32_t screen;  // screenOrderKey of the centroid's pixel, clamped to the image
};

// The order the visible faces are cast in (option faceOrder). It decides which cells and faces
// are still in the caches when a visible face starts, never the image (a pixel's pieces are
// composited in depth order whatever the order) nor the memory (computedFaces holds one visible
// face's faces, pixelPieces every re-entered pixel's pieces of the tile).
enum class FaceOrder { Screen, Depth };

// Sort by the order's key; ties broken by the face's key, so that the order (and every
// counter) is the same on every run.
template <class Real>
void sortVisibleFaces(std::pmr::vector<VisibleFace<Real>>& faces, FaceOrder order) {
  if (order == FaceOrder::Depth) {
    std::sort(faces.begin(), faces.end(),
              [](const auto& a, const auto& b) { return std::tie(a.depth, a.key) < std::tie(b.depth, b.key); });
  } else {
    std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) {
      return std::tie(a.screen, a.depth, a.key) < std::tie(b.screen, b.depth, b.key);
    });
  }
}

// Counters the inner loops bump; copied into FrameStats once per frame.
struct WalkCounters {
  std::uint64_t cellSteps = 0;
  std::uint64_t segments = 0;
  std::uint64_t facesCreated = 0;
  std::uint64_t degenerateEvents = 0;
  std::uint64_t lostWalks = 0;
};

// A pmr vector with the largest number of bytes it ever held at once, growth transients
// included (during a reallocation the old and the new buffer are both held).
template <class T>
struct TrackedVector {
  explicit TrackedVector(std::pmr::memory_resource* resource) : v(resource) {}
  std::pmr::vector<T> v;
  std::uint64_t peakBytes = 0;

  std::uint64_t bytes() const { return capacityBytes(v); }
  void notePeak(std::uint64_t extra = 0) { peakBytes = std::max(peakBytes, bytes() + extra); }

  // Make room for at least `n` elements, at least doubling; returns the bytes that were held
  // transiently on top of the new buffer (the old buffer, freed after the copy).
  std::uint64_t grow(std::size_t n) {
    if (n <= v.capacity()) return 0;
    const std::uint64_t old = bytes();
    v.reserve(std::max<std::size_t>({n, 2 * v.capacity(), 64}));
    notePeak(old);
    return old;
  }
  // Empty, with capacity for at least `n` elements and no transient (reallocated exactly).
  void reserveExact(std::size_t n) {
    if (v.capacity() < n) {
      v.clear();
      v.shrink_to_fit();
      v.reserve(n);
    }
    v.clear();
    notePeak();
  }
  // Resize to exactly `n` copies of `value` without a transient: an existing buffer of
  // another capacity is freed first.
  void assignExact(std::size_t n, const T& value) {
    if (v.capacity() != n) {
      v.clear();
      v.shrink_to_fit();
      v.reserve(n);
    }
    v.assign(n, value);
    notePeak();
  }
};

// computedFaces and its reuse policy. The paper's (ring = 0): emptied when the next visible
// face starts and grown to the largest set one visible face needs. With --option keepFaces: a
// ring of fixed capacity kept for the whole frame, so that a face crossed again by a later
// visible face is not created again; when full, the oldest record is overwritten and the
// slot that named it fails the owner check from then on.
template <class Real>
struct FaceStore {
  using Face = ComputedFace<Real>;
  explicit FaceStore(std::pmr::memory_resource* resource) : faces(resource) {}
  TrackedVector<Face> faces;
  std::size_t ring = 0;  // 0: the paper's store; otherwise its fixed capacity in faces
  std::size_t next = 0;  // once the ring is full: the record the next face overwrites

  // Empty, with the capacity the policy starts a frame with.
  void startFrame() {
    if (ring > 0) faces.reserveExact(ring);
    else if (faces.v.capacity() == 0) faces.grow(256);
    faces.v.clear();
    next = 0;
  }
  void startVisibleFace() {
    if (ring == 0) faces.v.clear();
  }
  // Store f; its index stays valid until `ring` more faces are added (forever in the paper's
  // store, until the visible face ends).
  std::uint32_t add(const Face& f) {
    if (ring == 0 || faces.v.size() < ring) {
      if (faces.v.size() == faces.v.capacity()) faces.grow(faces.v.size() + 1);
      faces.v.push_back(f);
      return std::uint32_t(faces.v.size() - 1);
    }
    const std::size_t at = next;
    next = next + 1 == ring ? 0 : next + 1;
    faces.v[at] = f;
    return std::uint32_t(at);
  }
};

}  // namespace umvr::vfray
