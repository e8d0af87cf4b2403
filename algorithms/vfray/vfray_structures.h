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

// How computedFaces is reused between visible faces (option faceStore, keepFaces).
//   Paper    the paper's: emptied when the next visible face starts, grown to the largest set
//            one visible face needs.
//   Recycle  the same buffer, grown by the same rule (when one visible face creates more faces
//            than it holds), so never bigger; but not emptied: once full, a new face overwrites
//            the oldest record, and a face a later visible face crosses again is found still
//            there. Records created for the current visible face are never overwritten.
//   Ring     --option keepFaces: a ring of fixed capacity kept for the whole frame; when full,
//            the oldest record is overwritten, even one of the current visible face.
// In every policy a slot that named an overwritten record fails the owner check from then on,
// and the face is created again, with the same bits.
enum class StorePolicy { Paper, Recycle, Ring };

template <class Real>
struct FaceStore {
  using Face = ComputedFace<Real>;
  explicit FaceStore(std::pmr::memory_resource* resource) : faces(resource) {}
  TrackedVector<Face> faces;
  StorePolicy policy = StorePolicy::Paper;
  std::size_t ring = 0;     // Ring: the fixed capacity in faces
  std::size_t next = 0;     // Ring, Recycle: the record the next face overwrites (size(): append)
  std::size_t current = 0;  // Recycle: faces created for the current visible face

  // Empty, with the capacity the policy starts a frame with.
  void startFrame() {
    if (policy == StorePolicy::Ring) faces.reserveExact(ring);
    else if (faces.v.capacity() == 0) faces.grow(256);
    faces.v.clear();
    next = 0;
  }
  void startVisibleFace() {
    if (policy == StorePolicy::Paper) faces.v.clear();
    current = 0;
  }
  // Store f; its index stays valid until the visible face ends (Paper, Recycle; in Recycle
  // perhaps longer) or until `ring` more faces are added (Ring).
  std::uint32_t add(const Face& f) {
    auto& v = faces.v;
    std::size_t at = v.size();  // append, unless the policy overwrites a record
    if (policy == StorePolicy::Recycle) {
      // The current visible face's records are the `current` ones before `next` (cyclically):
      // overwrite the one at `next` unless all are the current face's; wrap once the buffer is
      // full, append while it has room at the end.
      if (++current <= v.size()) {
        if (next == v.size() && v.size() == v.capacity()) next = 0;
        if (next < v.size()) at = next++;
      }
    } else if (policy == StorePolicy::Ring && v.size() >= ring) {
      at = next;
      next = next + 1 == ring ? 0 : next + 1;
    }
    if (at < v.size()) {
      v[at] = f;
      return std::uint32_t(at);
    }
    // One append site for every policy (two, and GCC stops inlining push_back).
    if (v.size() == v.capacity()) faces.grow(v.size() + 1);
    v.push_back(f);
    if (policy == StorePolicy::Recycle) next = v.size();
    return std::uint32_t(at);
  }
};

}  // namespace umvr::vfray
