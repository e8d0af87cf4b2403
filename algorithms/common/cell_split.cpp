#include "cell_split.h"

#include <algorithm>
#include <array>
#include <span>

#include "cell_topology.h"
#include "error.h"
#include "orientation.h"

namespace umvr {
namespace {

// A face as a list of local vertex numbers, outward for a positively oriented VTK cell.
using Face = std::vector<int>;

const std::vector<Face>& facesOf(VtkCellType t) {
  static const std::vector<Face> tet{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  static const std::vector<Face> hex{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  static const std::vector<Face> wedge{{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  static const std::vector<Face> pyramid{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  switch (t) {
    case VtkCellType::Tet: return tet;
    case VtkCellType::Hex: return hex;
    case VtkCellType::Wedge: return wedge;
    case VtkCellType::Pyramid: return pyramid;
  }
  return tet;
}

int idCount(VtkCellType t) {
  switch (t) {
    case VtkCellType::Tet: return 4;
    case VtkCellType::Hex: return 8;
    case VtkCellType::Wedge: return 6;
    case VtkCellType::Pyramid: return 5;
  }
  return 0;
}

const char* kindName(VtkCellType t) {
  switch (t) {
    case VtkCellType::Tet: return "tetrahedron";
    case VtkCellType::Hex: return "hexahedron";
    case VtkCellType::Wedge: return "wedge";
    case VtkCellType::Pyramid: return "pyramid";
  }
  return "?";
}

bool isKnownType(std::uint8_t t) { return t == 10 || t == 12 || t == 13 || t == 14; }

// A cell as it really is: its kind and its faces over global ids, outward.
struct RealCell {
  VtkCellType kind = VtkCellType::Tet;
  bool collapsed = false;
  std::vector<std::vector<std::uint32_t>> faces;
};

std::string describe(std::size_t c, VtkCellType t, std::span<const std::uint32_t> ids) {
  std::string s = "cell " + std::to_string(c) + " (" + kindName(t) + ", ids";
  for (std::uint32_t v : ids) s += " " + std::to_string(v);
  return s + ")";
}

// Drop the faces a repeated id collapses, and name what is left; refuse what is no cell.
RealCell realCell(std::size_t c, VtkCellType t, std::span<const std::uint32_t> ids, const std::string& source) {
  RealCell cell;
  cell.kind = t;
  std::vector<std::uint32_t> distinct(ids.begin(), ids.end());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  cell.collapsed = distinct.size() != ids.size();
  auto refuse = [&](const std::string& why) {
    throw inputError(source, 0, describe(c, t, ids) + " repeats a vertex id and " + why);
  };
  std::size_t triangles = 0, quads = 0;
  for (const Face& f : facesOf(t)) {
    std::vector<std::uint32_t> poly;
    for (int k : f)
      if (poly.empty() || poly.back() != ids[std::size_t(k)]) poly.push_back(ids[std::size_t(k)]);
    while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
    if (poly.size() < 3) continue;  // a face collapsed to an edge or a point
    std::vector<std::uint32_t> sorted = poly;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      refuse("folds a face onto itself, so it is no cell");
    (poly.size() == 3 ? triangles : quads) += 1;
    cell.faces.push_back(std::move(poly));
  }
  if (!cell.collapsed) return cell;
  if (cell.faces.size() < 4)
    refuse("collapses to a flat shape (" + std::to_string(cell.faces.size()) + " faces left), so it is no cell");
  // What is left must close: each edge used once in each direction.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& f : cell.faces)
    for (std::size_t k = 0; k < f.size(); ++k) edges.emplace_back(f[k], f[(k + 1) % f.size()]);
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const bool repeated = i + 1 < edges.size() && edges[i + 1] == edges[i];
    const bool paired = std::binary_search(edges.begin(), edges.end(), std::pair(edges[i].second, edges[i].first));
    if (repeated || !paired) refuse("collapses to a flat or open shape, so it is no cell");
  }
  const std::size_t v = distinct.size();
  if (v == 4 && triangles == 4 && quads == 0) cell.kind = VtkCellType::Tet;
  else if (v == 5 && triangles == 4 && quads == 1) cell.kind = VtkCellType::Pyramid;
  else if (v == 6 && triangles == 2 && quads == 3) cell.kind = VtkCellType::Wedge;
  else
    refuse("collapses to a shape with " + std::to_string(v) + " vertices, " + std::to_string(triangles) +
           " triangles and " + std::to_string(quads) + " quads, which is no tetrahedron, pyramid or wedge");
  return cell;
}

// The last `made` tets of mesh.cells, coned from `apex` over cell c's faces, must all turn the
// same way (the loader reorients a cell given inside out, tet by tet). Both orientations mean
// the cell is not star-shaped from its apex (concave or twisted): its tets would overlap and
// render a silently wrong image, so it is refused.
void checkConeOrientation(const Mesh& mesh, std::size_t made, std::uint32_t apex, std::size_t c, VtkCellType t,
                          std::span<const std::uint32_t> ids, const std::string& source) {
  std::size_t positive = 0, negative = 0;
  const std::uint32_t* v = mesh.cells.data() + (mesh.cells.size() - 4 * made);
  for (std::size_t k = 0; k < made; ++k, v += 4) {
    const int sign = orient3dSign(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
    positive += sign > 0;
    negative += sign < 0;
  }
  if (positive && negative)
    throw inputError(source, 0, describe(c, t, ids) + " is not star-shaped from its vertex " + std::to_string(apex) +
                                    " (concave or twisted): split into tets from it, " + std::to_string(positive) +
                                    " turn one way and " + std::to_string(negative) +
                                    " the other, and would overlap; write it as tetrahedra");
}

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void CellList::add(VtkCellType type, std::initializer_list<std::uint32_t> cellIds) {
  types.push_back(std::uint8_t(type));
  ids.insert(ids.end(), cellIds.begin(), cellIds.end());
  offsets.push_back(ids.size());
}

std::string CellSplitReport::note() const {
  std::string s;
  if (tetsMade) {
    std::string parts;
    auto part = [&](std::uint64_t cells, std::uint64_t made, const char* one, const char* many) {
      if (!cells) return;
      parts += (parts.empty() ? "" : ", ") + plural(cells, one, many) + " into " + std::to_string(made);
    };
    part(hexes, hexTets, "hexahedron", "hexahedra");
    part(wedges, wedgeTets, "wedge", "wedges");
    part(pyramids, pyramidTets, "pyramid", "pyramids");
    s = "split into " + std::to_string(tetsMade) + " tets (" + (parts.empty() ? "none split" : parts) + ", " +
        plural(tets, "tetrahedron", "tetrahedra") + " kept)";
  }
  if (collapsed)
    s += (s.empty() ? "" : "; ") + plural(collapsed, "cell", "cells") +
         " with repeated vertex ids read as the cell they collapse to";
  return s;
}

CellSplitReport assembleCells(Mesh& mesh, const CellList& cells, const std::string& source,
                              std::vector<std::uint64_t>* sourceCell) {
  CellSplitReport report;
  std::vector<RealCell> real;
  real.reserve(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::uint8_t t = cells.types[c];
    if (!isKnownType(t))
      throw inputError(source, 0, "cell " + std::to_string(c) + " has VTK type " + std::to_string(t) +
                                      "; supported: 10 (tetra), 12 (hexahedron), 13 (wedge), 14 (pyramid)");
    const auto type = VtkCellType(t);
    const std::span<const std::uint32_t> ids(cells.ids.data() + cells.offsets[c], cells.offsets[c + 1] - cells.offsets[c]);
    if (ids.size() != std::size_t(idCount(type)))
      throw inputError(source, 0, "cell " + std::to_string(c) + " (" + kindName(type) + ") has " +
                                      std::to_string(ids.size()) + " vertex ids, not " + std::to_string(idCount(type)));
    real.push_back(realCell(c, type, ids, source));
    const RealCell& r = real.back();
    report.collapsed += r.collapsed;
    switch (r.kind) {
      case VtkCellType::Tet: ++report.tets; break;
      case VtkCellType::Hex: ++report.hexes; break;
      case VtkCellType::Wedge: ++report.wedges; break;
      case VtkCellType::Pyramid: ++report.pyramids; break;
    }
  }
  if (sourceCell) sourceCell->clear();
  mesh.cells.clear();
  const bool allTets = report.tets == cells.size(), allHexes = report.hexes == cells.size();
  if ((allTets || allHexes) && !report.collapsed) {
    // Keep the cells as they are: the renderers walk tets and hexes natively.
    mesh.cellType = allTets ? CellType::Tet : CellType::Hex;
    mesh.cells = cells.ids;
    if (sourceCell)
      for (std::size_t c = 0; c < cells.size(); ++c) sourceCell->push_back(c);
    mesh.cellNote = report.note();
    return report;
  }
  mesh.cellType = CellType::Tet;
  mesh.cells.reserve(4 * (report.tets + 6 * report.hexes + 3 * report.wedges + 2 * report.pyramids));
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const RealCell& r = real[c];
    std::size_t made = 0;
    if (r.kind == VtkCellType::Tet && !r.collapsed) {
      mesh.cells.insert(mesh.cells.end(), cells.ids.begin() + std::ptrdiff_t(cells.offsets[c]),
                        cells.ids.begin() + std::ptrdiff_t(cells.offsets[c + 1]));
      made = 1;
    } else {
      // Cone from the smallest id over the faces that do not hold it; a quad holding it is
      // split through it (it is the quad's smallest too), so both its triangles are skipped.
      std::uint32_t apex = r.faces.front().front();
      for (const auto& f : r.faces) apex = std::min(apex, *std::min_element(f.begin(), f.end()));
      for (const auto& f : r.faces) {
        Tri tris[2];
        int n = 1;
        if (f.size() == 3) {
          tris[0] = {f[0], f[1], f[2]};
        } else {
          const std::uint32_t q[4] = {f[0], f[1], f[2], f[3]};
          splitQuad(q, tris[0], tris[1]);
          n = 2;
        }
        for (int k = 0; k < n; ++k) {
          const Tri& t = tris[k];
          if (t[0] == apex || t[1] == apex || t[2] == apex) continue;
          mesh.cells.insert(mesh.cells.end(), {apex, t[0], t[1], t[2]});
          ++made;
        }
      }
      const std::span<const std::uint32_t> ids(cells.ids.data() + cells.offsets[c], cells.offsets[c + 1] - cells.offsets[c]);
      checkConeOrientation(mesh, made, apex, c, VtkCellType(cells.types[c]), ids, source);
    }
    if (sourceCell) sourceCell->insert(sourceCell->end(), made, c);
    if (r.kind == VtkCellType::Tet) continue;
    report.tetsMade += made;
    (r.kind == VtkCellType::Hex ? report.hexTets : r.kind == VtkCellType::Wedge ? report.wedgeTets : report.pyramidTets) += made;
  }
  report.tetsMade += report.tets;
  mesh.cellNote = report.note();
  return report;
}

void checkDistinctIds(const Mesh& mesh, const std::string& source) {
  const int stride = mesh.stride();
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    std::array<std::uint32_t, 8> v{};
    std::copy_n(mesh.cell(c), stride, v.begin());
    std::sort(v.begin(), v.begin() + stride);
    const auto at = std::adjacent_find(v.begin(), v.begin() + stride);
    if (at != v.begin() + stride)
      throw inputError(source, 0, "cell " + std::to_string(c) + " repeats vertex id " + std::to_string(*at) +
                                      (mesh.cellType == CellType::Hex
                                           ? " (a collapsed hexahedron: write it as a VTK file, whose reader turns it into the cell it is)"
                                           : ""));
  }
}

}  // namespace umvr
