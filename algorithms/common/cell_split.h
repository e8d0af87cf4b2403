// Cells as VTK files hold them (tetra 10, hexahedron 12, wedge 13, pyramid 14, in any mix,
// ids possibly repeated) made into a Mesh, which has one cell type. A mesh of proper tets or
// of proper hexes is kept as it is; any other mix is split into tets, each cell coned from
// its smallest vertex id over its faces, quads split through their smallest id (the rule of
// cell_topology.h), so the two cells sharing a quad split it the same way. A cell that
// repeats an id is first turned into the cell it really is (a hex with a collapsed top is a
// pyramid, one with two collapsed edges a wedge); what collapses to no cell is refused with
// the file and the cell number (algorithms/common/README.md, "Cells"), and so is a cell whose
// tets, coned from its smallest id, would turn both ways (one not star-shaped from that vertex:
// concave or twisted).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mesh.h"

namespace umvr {

enum class VtkCellType : std::uint8_t { Tet = 10, Hex = 12, Wedge = 13, Pyramid = 14 };

struct CellList {
  std::vector<std::uint8_t> types;       // VTK cell type per cell
  std::vector<std::uint64_t> offsets{0};  // cell c's ids are ids[offsets[c] .. offsets[c+1])
  std::vector<std::uint32_t> ids;
  std::size_t size() const { return types.size(); }
  void add(VtkCellType type, std::initializer_list<std::uint32_t> cellIds);
};

// What assembleCells did, for the stats: cells by the kind they really are, how many of them
// had repeated ids, and the tets made when the mesh was split.
struct CellSplitReport {
  std::uint64_t tets = 0, hexes = 0, wedges = 0, pyramids = 0;
  std::uint64_t collapsed = 0;   // cells with repeated ids turned into a smaller kind
  std::uint64_t tetsMade = 0;    // 0 when the cells were kept as they are
  std::uint64_t hexTets = 0, wedgeTets = 0, pyramidTets = 0;  // tets made from each kind
  // "" when kept; else e.g. "split into tets: 4 hexahedra into 24, 2 wedges into 6; 1 cell with
  // repeated ids read as the cell it collapses to"
  std::string note() const;
};

// Fill mesh.cellType and mesh.cells from `cells` (ids already checked in range) and set
// mesh.cellNote; `sourceCell`, when given, receives for every mesh cell the index of the cell
// of `cells` it came from. Throws InputError naming `source` and the cell for a cell of
// another type, a wrong id count, ids that collapse to no cell, or a split cell whose tets
// would turn both ways (mesh.points must be set).
CellSplitReport assembleCells(Mesh& mesh, const CellList& cells, const std::string& source,
                              std::vector<std::uint64_t>* sourceCell = nullptr);

// Refuse a cell that repeats a vertex id (finalizeMesh: loaders of tets or hexes that do not
// go through assembleCells).
void checkDistinctIds(const Mesh& mesh, const std::string& source);

}  // namespace umvr
