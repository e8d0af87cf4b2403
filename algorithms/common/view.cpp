#include "view.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "error.h"

namespace umvr {

void validateView(const View& v) {
  if (!isFinite(v.dir) || length(v.dir) == 0) throw InputError("--dir: must be a finite non-zero vector");
  if (!isFinite(v.up) || length(v.up) == 0) throw InputError("--up: must be a finite non-zero vector");
  if (!isFinite(v.center)) throw InputError("--center: must be finite");
  if (length(cross(normalize(v.dir), normalize(v.up))) < 1e-9)
    throw InputError("--up: must not be parallel to --dir");
  if (!(v.width > 0) || !std::isfinite(v.width)) throw InputError("--width: must be a positive number");
  if (v.imageWidth <= 0 || v.imageHeight <= 0) throw InputError("--size: width and height must be positive");
}

Camera::Camera(const View& view) : view_(view) {
  validateView(view);
  view_.dir = normalize(view.dir);
  right_ = normalize(cross(view_.dir, view.up));
  upPrime_ = cross(right_, view_.dir);
  scale_ = view_.imageWidth / view_.width;
}

Vec3 Camera::rayOrigin(int i, int j) const {
  const double w = view_.width;
  const double h = w * view_.imageHeight / view_.imageWidth;
  return view_.center + right_ * (((i + 0.5) / view_.imageWidth - 0.5) * w) +
         upPrime_ * ((0.5 - (j + 0.5) / view_.imageHeight) * h);
}

View fitView(const Mesh& mesh, Vec3 dir, Vec3 up, int imageWidth, int imageHeight, double margin) {
  View v;
  v.dir = dir;
  v.up = up;
  v.imageWidth = imageWidth;
  v.imageHeight = imageHeight;
  validateView(View{dir, up, {0, 0, 0}, 1.0, std::max(imageWidth, 1), std::max(imageHeight, 1)});
  const Vec3 d = normalize(dir);
  const Vec3 r = normalize(cross(d, up));
  const Vec3 u = cross(r, d);
  const Bounds b = mesh.bounds();
  double rLo = INFINITY, rHi = -INFINITY, uLo = INFINITY, uHi = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z};
    rLo = std::min(rLo, dot(p, r));
    rHi = std::max(rHi, dot(p, r));
    uLo = std::min(uLo, dot(p, u));
    uHi = std::max(uHi, dot(p, u));
  }
  const double aspect = double(imageHeight) / imageWidth;
  double w = std::max(rHi - rLo, (uHi - uLo) / aspect);
  if (!(w > 0)) w = 1;
  v.width = w * (1 + 2 * margin);
  // Centre on the box, keeping the depth coordinate of the box centre.
  v.center = r * (0.5 * (rLo + rHi)) + u * (0.5 * (uLo + uHi)) + d * dot(b.center(), d);
  return v;
}

bool pixelRange(double uLo, double uHi, double vLo, double vHi, int imageWidth, int imageHeight, PixelRange& out) {
  const double u0 = uLo - 0.5, u1 = uHi - 0.5, v0 = vLo - 0.5, v1 = vHi - 0.5;
  // floor(u0) <= W - 1 iff u0 < W; ceil(u1) >= 0 iff u1 > -1 (false for NaN).
  if (!(u1 > -1 && v1 > -1 && u0 < imageWidth && v0 < imageHeight)) return false;
  out.i0 = clampedFloor(u0, 0, imageWidth - 1);
  out.i1 = clampedCeil(u1, 0, imageWidth - 1);
  out.j0 = clampedFloor(v0, 0, imageHeight - 1);
  out.j1 = clampedCeil(v1, 0, imageHeight - 1);
  return out.i0 <= out.i1 && out.j0 <= out.j1;
}

void checkFloatDepths(double minDepth, double maxDepth) {
  const double span = maxDepth - minDepth, far = std::max(std::abs(minDepth), std::abs(maxDepth));
  if (far <= 1e30 && !(span > 0 && span < 1e-30)) return;
  std::ostringstream o;
  o.precision(3);
  o << "--option precision=float: the mesh's depths span " << span << " world units out to " << far
    << ", beyond single precision (spans of 1e-30 to 1e30); rescale the mesh or use precision=double";
  throw InputError(o.str());
}

}  // namespace umvr
