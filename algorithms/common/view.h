// The one camera of the suite (ARCHITECTURE.md §2): orthographic, rays along `dir`. All ray
// generation lives here; algorithms work in view space, where pixel (i, j)'s ray is the
// point (i + 0.5, j + 0.5) and depth is the distance along `dir` in world units.
#pragma once
#include <cstdint>

#include "mesh.h"
#include "predicates.h"
#include "vec.h"

namespace umvr {

struct View {
  Vec3 dir{0, 0, -1};  // direction rays travel
  Vec3 up{0, 1, 0};
  Vec3 center{0, 0, 0};
  double width = 1;  // world units across the image
  int imageWidth = 512;
  int imageHeight = 512;
};

// Fit the mesh's bounding box with a margin (fraction of the box's projected extent on each
// side), keeping dir and up.
View fitView(const Mesh& mesh, Vec3 dir, Vec3 up, int imageWidth, int imageHeight,
             double margin = 0.05);

// Throws InputError when dir or up is zero or non-finite, or dir is parallel to up, or
// width or image size is not positive.
void validateView(const View& view);

template <class Real>
struct ViewPoint {  // a vertex in view space
  Real u, v, z;
};

class Camera {
 public:
  explicit Camera(const View& view);

  // World → view space: u in pixels from the left, v in pixels from the top, z along dir.
  Vec3 project(const Vec3& p) const {
    const Vec3 d = p - view_.center;
    return {dot(d, right_) * scale_ + 0.5 * view_.imageWidth,
            0.5 * view_.imageHeight - dot(d, upPrime_) * scale_, dot(d, view_.dir)};
  }
  // View-space sample point of pixel (i, j).
  static P2 pixelCenter(int i, int j) { return {i + 0.5, j + 0.5}; }
  // World-space origin of pixel (i, j)'s ray (the point on the line at depth 0).
  Vec3 rayOrigin(int i, int j) const;

  const View& view() const { return view_; }
  Vec3 dir() const { return view_.dir; }
  Vec3 right() const { return right_; }
  Vec3 upPrime() const { return upPrime_; }
  double pixelsPerUnit() const { return scale_; }

 private:
  View view_;
  Vec3 right_, upPrime_;
  double scale_;  // pixels per world unit
};

// floor(x) and ceil(x) for |x| < 2^31, in integer arithmetic: the portable x86-64 build has no
// rounding instruction, so std::floor is a libm call of about 50 instructions, and these run
// for every projected face (and every row of it) of every frame.
inline int floorInt(double x) {
  const int n = int(x);
  return double(n) > x ? n - 1 : n;
}
inline int ceilInt(double x) {
  const int n = int(x);
  return double(n) < x ? n + 1 : n;
}
// The same clamped to [lo, hi], for any x (NaN gives lo).
inline int clampedFloor(double x, int lo, int hi) {
  if (!(x > lo)) return lo;  // floor(x) <= lo
  if (x >= hi) return hi;    // floor(x) >= hi
  return floorInt(x);        // lo < x < hi: in range
}
inline int clampedCeil(double x, int lo, int hi) {
  if (!(x > lo)) return lo;   // ceil(x) <= lo
  if (x > hi - 1) return hi;  // ceil(x) >= hi
  return ceilInt(x);
}

// Pixels whose centres may lie in a projected triangle or box [uLo, uHi] × [vLo, vHi]:
// columns i from floor(uLo - 0.5) to ceil(uHi - 0.5) (one guard pixel each side of the
// centres inside, so that the exact predicate decides the edges), rows likewise, clamped to
// the image. Returns false when empty (a NaN bound included).
struct PixelRange {
  int i0, i1, j0, j1;  // inclusive
};
// Out of line: inline, it moved GCC's inlining of the walks' orientation filter (ME-Ray +6
// instructions a step); it runs once per projected face.
bool pixelRange(double uLo, double uHi, double vLo, double vHi, int imageWidth, int imageHeight,
                PixelRange& out);

// Depths in single precision must keep their differences: a depth beyond about 1e30 or a
// depth span below about 1e-30 world units (a mesh scaled by 1e120 or 1e-150) would round
// to infinity or to one value and render a silently blank image. Throws InputError naming
// the option instead (Bunyk's default and VF-Ray's precision=float).
void checkFloatDepths(double minDepth, double maxDepth);

}  // namespace umvr
