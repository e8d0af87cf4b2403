// The scene's mesh: input owned by the harness, never counted against an algorithm.
// Vertex positions and one scalar per vertex in double; cells are tetrahedra or hexahedra
// (VTK vertex order) as uint32 indices with a fixed stride. Every derived structure (faces,
// neighbours, use sets, boundary) is built by the algorithm that needs it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vec.h"

namespace umvr {

enum class CellType : std::uint8_t { Tet = 10, Hex = 12 };  // VTK cell type codes

constexpr int verticesPerCell(CellType t) { return t == CellType::Tet ? 4 : 8; }
constexpr int trianglesPerCell(CellType t) { return t == CellType::Tet ? 4 : 12; }

struct Mesh {
  std::vector<Vec3> points;
  std::vector<double> scalars;
  CellType cellType = CellType::Tet;
  std::vector<std::uint32_t> cells;  // cellCount() * verticesPerCell(cellType)
  std::size_t zeroVolumeCells = 0;   // set by finalizeMesh
  std::size_t reorientedCells = 0;   // set by finalizeMesh
  std::string label;                 // file name or generator description
  std::string cellNote;    // how the file's cells became these (cell_split.h); "" when as read
  std::string scalarNote;  // which array is the scalar and how it was made; "" for the default

  int stride() const { return verticesPerCell(cellType); }
  std::size_t cellCount() const { return cells.size() / std::size_t(stride()); }
  const std::uint32_t* cell(std::size_t c) const { return cells.data() + c * std::size_t(stride()); }
  Bounds bounds() const;
  std::pair<double, double> scalarRange() const;
  std::size_t bytes() const;
};

// Validate and normalise a freshly loaded mesh: indices in range, finite coordinates and
// scalars, at least one cell; orient every cell to positive volume by its exact sign
// (cellVolumeSign; a hex is mirrored by swapping its bottom and top quads), count zero-volume
// cells and keep them.
// Throws InputError naming `source`.
void finalizeMesh(Mesh& mesh, const std::string& source);

// Signed volume of a tetrahedron, six times, in plain double (for measures; orientation is
// decided by the exact orient3dSign of orientation.h).
double tetVolume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double cellVolume(const Mesh& mesh, std::size_t c);

}  // namespace umvr
