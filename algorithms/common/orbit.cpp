#include "orbit.h"

#include <cmath>

#include "error.h"

namespace umvr {
namespace {

// Rodrigues' rotation of v about the unit axis k by `degrees` (right-handed).
Vec3 rotated(const Vec3& v, const Vec3& k, double degrees) {
  const double a = degrees * (std::acos(-1.0) / 180), c = std::cos(a), s = std::sin(a);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
}

}  // namespace

void orbit(Vec3& dir, Vec3& up, double azimuthDeg, double elevationDeg) {
  if (azimuthDeg == 0 && elevationDeg == 0) return;
  if (length(dir) == 0 || length(up) == 0 || length(cross(normalize(dir), normalize(up))) < 1e-9)
    throw InputError("--azimuth/--elevation: need a view direction not parallel to the up vector");
  const double dirLength = length(dir);
  Vec3 d = normalize(dir), u = normalize(up);
  d = rotated(d, u, azimuthDeg);
  const Vec3 right = normalize(cross(d, u));
  u = cross(right, d);  // orthogonal to d, in the plane of d and the given up
  d = rotated(d, -right, elevationDeg);
  u = rotated(u, -right, elevationDeg);
  dir = d * dirLength;
  up = u;
}

}  // namespace umvr
