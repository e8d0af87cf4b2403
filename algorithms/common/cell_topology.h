// Triangular faces of cells. Tet face k is opposite local vertex k, oriented outward for a
// positively oriented tet. A hex (VTK order) has six quads, each split into two triangles
// along the diagonal through its smallest global vertex index, so both cells sharing the
// quad split it the same way (ARCHITECTURE.md §2).
#pragma once
#include <array>
#include <cstdint>

#include "mesh.h"

namespace umvr {

using Tri = std::array<std::uint32_t, 3>;  // global vertex indices, outward orientation

inline constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
inline constexpr int kHexQuads[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                        {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
// A hex as six tets around its diagonal 0-6, each positive for an undistorted, positively
// oriented hex: the decomposition whose summed volume is the hex's (cellVolume).
inline constexpr int kHexSixTets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                          {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};

// Split a quad (outward order a,b,c,d) along the diagonal through its smallest index.
inline void splitQuad(const std::uint32_t q[4], Tri& t0, Tri& t1) {
  std::uint32_t m = q[0];
  int at = 0;
  for (int i = 1; i < 4; ++i)
    if (q[i] < m) m = q[i], at = i;
  if (at == 0 || at == 2) {
    t0 = {q[0], q[1], q[2]};
    t1 = {q[0], q[2], q[3]};
  } else {
    t0 = {q[0], q[1], q[3]};
    t1 = {q[1], q[2], q[3]};
  }
}

// Fill `out` with the cell's outward triangles; returns their count (4 or 12). For a hex,
// triangles 2k and 2k+1 come from quad k.
inline int cellTriangles(const Mesh& mesh, std::size_t c, Tri out[12]) {
  const std::uint32_t* v = mesh.cell(c);
  if (mesh.cellType == CellType::Tet) {
    for (int f = 0; f < 4; ++f) out[f] = {v[kTetFaces[f][0]], v[kTetFaces[f][1]], v[kTetFaces[f][2]]};
    return 4;
  }
  for (int q = 0; q < 6; ++q) {
    const std::uint32_t quad[4] = {v[kHexQuads[q][0]], v[kHexQuads[q][1]], v[kHexQuads[q][2]],
                                   v[kHexQuads[q][3]]};
    splitQuad(quad, out[2 * q], out[2 * q + 1]);
  }
  return 12;
}

// Orientation-free identity of a triangle: its indices sorted ascending.
inline Tri sortedTri(Tri t) {
  if (t[0] > t[1]) std::swap(t[0], t[1]);
  if (t[1] > t[2]) std::swap(t[1], t[2]);
  if (t[0] > t[1]) std::swap(t[0], t[1]);
  return t;
}

}  // namespace umvr
