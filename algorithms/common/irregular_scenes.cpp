#include "irregular_scenes.h"

#include <string>

#include "synthetic.h"

namespace umvr {

Mesh cappedTripod(double lift, bool flatFirst) {
  Mesh m;
  // A, B, C, Q (interior to ABC), P (apex).
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, lift}, {0.3, 0.3, 1}};
  m.scalars = {0.0, 0.5, 1.0, 1.0, 0.2};
  // ABCQ in this order has its face ABC facing -z (the boundary) and ABQ, BCQ, CAQ facing the
  // tripod, as a neighbour's must.
  const std::vector<std::uint32_t> cap = {0, 1, 2, 3};
  const std::vector<std::uint32_t> tripod = {0, 1, 3, 4, 1, 2, 3, 4, 2, 0, 3, 4};
  if (flatFirst) m.cells = cap, m.cells.insert(m.cells.end(), tripod.begin(), tripod.end());
  else m.cells = tripod, m.cells.insert(m.cells.end(), cap.begin(), cap.end());
  m.label = lift == 0 ? "capped-tripod-flat" : "capped-tripod-sliver";
  finalizeMesh(m, m.label);
  return m;
}

Mesh unweldedPair(int n, GridSplit split) {
  GridSpec s;
  s.nx = s.ny = s.nz = n;
  s.split = split;
  s.scalar = [](const Vec3& p) { return (p.x + 2 * p.y + 3 * p.z) / 7.0; };
  s.lo = {0, 0, 0};
  s.hi = {1, 1, 1};
  Mesh m = makeGrid(s);
  s.lo = {1, 0, 0};
  s.hi = {2, 1, 1};
  const Mesh right = makeGrid(s);
  const auto base = std::uint32_t(m.points.size());
  m.points.insert(m.points.end(), right.points.begin(), right.points.end());
  m.scalars.insert(m.scalars.end(), right.scalars.begin(), right.scalars.end());
  for (std::uint32_t v : right.cells) m.cells.push_back(base + v);
  m.label = std::string("unwelded-pair-") + (split == GridSplit::Hex ? "hex" : "tet");
  finalizeMesh(m, m.label);
  return m;
}

std::vector<HardScene> irregularScenes(int size) {
  struct Recipe {
    std::string name;
    const char* tests;
    Mesh mesh;
    Vec3 dir, up;
  };
  const Vec3 yUp{0, 1, 0};
  const Vec3 up{0, 0, 1}, below{0.21, 0.17, 1}, aboveOblique{-0.23, -0.31, -1};
  std::vector<Recipe> recipes;
  for (bool flatFirst : {false, true}) {
    const std::string order = flatFirst ? "-flat-first" : "";
    recipes.push_back({"flat-cap-from-below" + order, "a flat tet under three tets: faces at one depth, different scalars",
                       cappedTripod(0, flatFirst), up, yUp});
    recipes.push_back({"flat-cap-from-above" + order, "rays leave the tripod through the flat tet", cappedTripod(0, flatFirst),
                       {0, 0, -1}, yUp});
    recipes.push_back({"flat-cap-oblique" + order, "the flat tet seen obliquely from below", cappedTripod(0, flatFirst), below,
                       yUp});
    recipes.push_back({"sliver-cap-oblique" + order, "a 1e-12 sliver under three tets", cappedTripod(1e-12, flatFirst),
                       aboveOblique, yUp});
  }
  recipes.push_back({"seam-tet", "an unwelded seam of two tet grids", unweldedPair(3, GridSplit::Tet6),
                     {0.55, -0.35, -0.76}, yUp});
  recipes.push_back({"seam-tet5", "an unwelded seam of two 5-tet grids (non-matching triangulations)",
                     unweldedPair(2, GridSplit::Tet5), {-0.6, 0.3, -0.74}, yUp});
  recipes.push_back({"seam-hex", "an unwelded seam of two hex grids", unweldedPair(3, GridSplit::Hex),
                     {0.55, -0.35, -0.76}, yUp});
  std::vector<HardScene> out;
  for (Recipe& r : recipes) {
    const View v = fitView(r.mesh, r.dir, r.up, size, size);
    const auto [lo, hi] = r.mesh.scalarRange();
    TransferFunction tf = TransferFunction::preset("default", lo, hi, r.mesh.bounds().diagonal());
    out.push_back({r.name, r.tests, std::move(r.mesh), v, std::move(tf), false});
  }
  return out;
}

}  // namespace umvr
