// Exact cell orientation (CGAL's exact-predicates kernel, kept in orientation.cpp because it
// is slow to compile): the loader orients cells by these signs, so that rounding can never
// leave a sliver inverted or call a flat cell positive, and the algorithms that treat
// zero-volume cells apart (ZSweep's tie rule) see the same cells as the loader.
#pragma once
#include <cstddef>

#include "mesh.h"

namespace umvr {

// Sign of the determinant [b - a, c - a, d - a] (+1, 0, -1), exactly: the sign of
// tetVolume6(a, b, c, d) computed without rounding.
int orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Exact sign of cell c's volume: a tet's orientation; a hex's is the sign of the exact sum
// of its six-tet decomposition around diagonal 0-6 (kHexSixTets).
int cellVolumeSign(const Mesh& mesh, std::size_t c);

}  // namespace umvr
