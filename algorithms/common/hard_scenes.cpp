#include "hard_scenes.h"

#include <cmath>
#include <string>

#include "synthetic.h"

namespace umvr {
namespace {

// A view of an n³ lattice of unit cells at 2 pixels per cell, so that every vertex projects
// onto a pixel centre and every other pixel centre lies on a cell's mid-line.
View latticeView(const Mesh& m, Vec3 dir, Vec3 up, int size) {
  View v = fitView(m, dir, up, size, size, 0.0);
  v.width = size / 2.0;  // 2 pixels per world unit
  const Vec3 d = normalize(dir), r = normalize(cross(d, up)), u = cross(r, d);
  // Put vertex (0,0,0) (the lattice origin after centering) on the centre of the middle pixel.
  const Vec3 c = m.bounds().center();
  const Vec3 origin{std::round(c.x), std::round(c.y), std::round(c.z)};
  // u_pix = (p - center)·r · 2 + size/2 must be k + 0.5 for lattice points: offset by 0.25 world
  // units when size is even, 0 when odd.
  const double shift = (size % 2 == 0) ? 0.25 : 0.0;
  v.center = origin + r * (-shift) + u * (shift);
  return v;
}

TransferFunction tfFor(const Mesh& m, double lengthScale) {
  const auto [lo, hi] = m.scalarRange();
  return TransferFunction::preset("default", lo, hi, lengthScale);
}

Mesh nonPlanarHex(int n) {
  GridSpec s;
  s.nx = s.ny = s.nz = n;
  s.hi = {double(n), double(n), double(n)};
  s.split = GridSplit::Hex;
  Mesh m = makeGrid(s);
  // Push interior vertices off the lattice so that hex faces are not planar (deterministic).
  const double eps = 1e-9;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    Vec3& p = m.points[i];
    const bool interior = p.x > eps && p.x < n - eps && p.y > eps && p.y < n - eps && p.z > eps && p.z < n - eps;
    if (!interior) continue;
    const double h = std::sin(12.9898 * p.x + 78.233 * p.y + 37.719 * p.z) * 43758.5453;
    const double f = h - std::floor(h);
    p = p + Vec3{0.18 * (f - 0.5), 0.15 * (0.5 - f), 0.2 * (f * f - 0.3)};
  }
  m.label = "nonplanar-hex-" + std::to_string(n);
  return m;
}

}  // namespace

std::vector<HardScene> hardScenes(int size) {
  const int n = 8;
  const Vec3 axis{0, 0, -1}, yUp{0, 1, 0};
  const Vec3 oblique{-0.31, -0.47, -0.83};
  // Each scene is an n³ grid of unit cells (or the non-planar hex grid), a view, and an
  // optional scale and offset applied to the unit grid. The lattice-aligned views are the
  // degenerate ones: there rays pass exactly through vertices, along edges and in face planes.
  struct Recipe {
    const char* name;
    const char* tests;
    const char* shape;  // makeShape name, or "nonplanar-hex"
    GridSplit split;
    Vec3 dir, up;
    bool lattice;
    double scale = 1.0;
    Vec3 offset{0, 0, 0};
  };
  const Recipe recipes[] = {
      {"tet5-axis", "5-tet grid along an axis: rays along edges, through vertices, in face planes", "cube",
       GridSplit::Tet5, axis, yUp, true},
      {"tet6-axis", "6-tet grid along an axis: rays along edges and through vertices", "cube", GridSplit::Tet6, axis,
       yUp, true},
      {"tet6-diagonal", "view along the cells' main diagonal: rays through chains of vertices", "cube",
       GridSplit::Tet6, {-1, -1, -1}, yUp, true},
      {"tet6-face-plane", "view lying in the x=y face planes of the 6-tet split", "cube", GridSplit::Tet6, {1, 1, 0},
       {0, 0, 1}, true},
      {"tet5-face-diagonal", "view along face diagonals of a 5-tet grid: rays in face planes", "cube",
       GridSplit::Tet5, {0, -1, -1}, yUp, true},
      {"tunnel-end-on", "tunnel seen end-on: rays along the tunnel's boundary faces", "tunnel", GridSplit::Tet5, axis,
       yUp, true},
      {"tunnel-oblique", "non-convex: rays leave and re-enter the mesh", "tunnel", GridSplit::Tet5, oblique, yUp,
       false},
      {"cavity", "closed cavity: inner boundary faces are never visible from outside", "cavity", GridSplit::Tet5,
       oblique, yUp, false},
      {"components", "two disjoint components overlapping in the image", "components", GridSplit::Tet6,
       {-0.9, -0.1, -0.4}, yUp, false},
      {"ushape", "concave along the view: each ray crosses the mesh twice", "ushape", GridSplit::Tet5,
       {0.05, -0.07, -1}, yUp, false},
      {"translated-1e6", "coordinates near 1e6: cancellation in view transform and planes", "cube", GridSplit::Tet5,
       oblique, yUp, false, 1.0, {1e6, 1e6, 1e6}},
      {"scaled-1e-6", "cells of size 1e-6 with tau scaled to match", "cavity", GridSplit::Tet5, oblique, yUp, false,
       1e-6},
      {"hex-axis", "hex grid along an axis: rays along edges and quad diagonals", "tunnel", GridSplit::Hex, axis, yUp,
       true},
      {"hex-oblique", "hex grid with a cavity, oblique view", "cavity", GridSplit::Hex, oblique, yUp, false},
      {"hex-nonplanar", "hexes with non-planar faces (split into two triangles per quad)", "nonplanar-hex",
       GridSplit::Hex, oblique, yUp, false},
  };
  std::vector<HardScene> out;
  for (const Recipe& r : recipes) {
    Mesh m;
    if (std::string(r.shape) == "nonplanar-hex") {
      m = nonPlanarHex(6);
    } else {
      m = makeShape(r.shape, n, r.split);
      transformMesh(m, double(n), {0, 0, 0});  // unit cells
      if (r.scale != 1.0 || r.offset != Vec3{0, 0, 0}) transformMesh(m, r.scale, r.offset);
    }
    const View v = r.lattice ? latticeView(m, r.dir, r.up, size) : fitView(m, r.dir, r.up, size, size);
    // The TF's length scale follows the mesh, so scaled scenes keep the same optical depths.
    TransferFunction tf = tfFor(m, m.bounds().diagonal());
    out.push_back({r.name, r.tests, std::move(m), v, std::move(tf), r.lattice});
  }
  return out;
}

std::vector<HardScene> hardScenes(int size, CellType type) {
  std::vector<HardScene> all = hardScenes(size), out;
  for (auto& s : all)
    if (s.mesh.cellType == type) out.push_back(std::move(s));
  return out;
}

}  // namespace umvr
