// TetGen .node / .ele files (TetGen manual, "File formats"). Records are one per line and
// '#' starts a comment. The .node header is "<points> <dimension 3> <attributes>
// <boundary markers 0|1>", its records "<index> x y z [attributes] [marker]"; the first
// attribute becomes the scalar (0 without one). The .ele header is "<tets> <4|10> <attributes>",
// its records "<index> v1 ... vk [attributes]"; only the four corners of a 10-node tet are
// kept. Numbering starts at the .node file's first index (0 or 1) and runs on consecutively.
#include "error.h"
#include "mesh_io.h"
#include "text_reader.h"

namespace umvr {
namespace {

// Record i's leading index: the first record sets the numbering base (0 or 1), the others
// must run on from it. Returns the base.
std::int64_t recordIndex(io::TextReader& r, const char* what, std::int64_t i, std::int64_t base,
                         const std::string& noun, const std::string& hint) {
  const io::What field{what, std::uint64_t(i)};
  if (i == 0) return r.integer(field, 0, 1);
  const std::int64_t index = r.integer(field, 0, INT64_MAX);
  if (index != base + i)
    r.fail(noun + " index " + std::to_string(index) + " where " + std::to_string(base + i) + " was expected" + hint);
  return base;
}

}  // namespace

Mesh parseTetgen(std::string_view node, const std::string& nodeSource, std::string_view ele,
                 const std::string& eleSource) {
  Mesh m;
  m.cellType = CellType::Tet;
  std::int64_t base = 0;
  {
    io::TextReader r(node, nodeSource, '#');
    if (r.atEnd()) throw inputError(nodeSource, 0, "empty file (expected '<points> 3 <attributes> <markers>')");
    const std::int64_t n = r.integer("point count", 1, 0xffffffffll);
    const std::int64_t dim = r.integer("dimension", 0, 1 << 20);
    if (dim != 3) r.fail("dimension " + std::to_string(dim) + " (only 3-D meshes)");
    const std::int64_t attributes = r.integer("attribute count", 0, 1 << 20);
    const std::int64_t markers = r.integer("boundary marker flag", 0, 1);
    r.endOfLine();
    r.setLineRecords(true);
    const std::uint64_t perPoint = 4 + std::uint64_t(attributes) + std::uint64_t(markers);
    r.requireTokens(std::uint64_t(n), perPoint, "points");
    m.points.resize(std::size_t(n));
    m.scalars.resize(std::size_t(n));
    for (std::int64_t i = 0; i < n; ++i) {
      r.nextRecord();
      base = recordIndex(r, "index of point record", i, base, "point", " (indices run on from the first)");
      Vec3& p = m.points[std::size_t(i)];
      p.x = r.real({"x of point record", std::uint64_t(i)});
      p.y = r.real({"y of point record", std::uint64_t(i)});
      p.z = r.real({"z of point record", std::uint64_t(i)});
      for (std::int64_t a = 0; a < attributes; ++a) {
        const double v = r.real({"attribute of point record", std::uint64_t(i)});
        if (a == 0) m.scalars[std::size_t(i)] = v;
      }
      if (markers) r.integer({"boundary marker of point record", std::uint64_t(i)}, INT64_MIN, INT64_MAX);
      r.endOfLine();
    }
    if (!r.atEnd()) r.fail("unexpected data after the last of " + std::to_string(n) + " points (is the count right?)");
  }
  {
    io::TextReader r(ele, eleSource, '#');
    if (r.atEnd()) throw inputError(eleSource, 0, "empty file (expected '<tetrahedra> 4 <attributes>')");
    const std::int64_t n = r.integer("tetrahedron count", 1, 0xffffffffll);
    const std::int64_t corners = r.integer("nodes per tetrahedron", 0, 1 << 20);
    if (corners != 4 && corners != 10) r.fail(std::to_string(corners) + " nodes per tetrahedron (expected 4 or 10)");
    const std::int64_t attributes = r.integer("attribute count", 0, 1 << 20);
    r.endOfLine();
    r.setLineRecords(true);
    r.requireTokens(std::uint64_t(n), 1 + std::uint64_t(corners) + std::uint64_t(attributes), "tetrahedra");
    const std::int64_t points = std::int64_t(m.points.size());
    m.cells.resize(std::size_t(n) * 4);
    std::int64_t eleBase = 0;
    for (std::int64_t c = 0; c < n; ++c) {
      r.nextRecord();
      eleBase = recordIndex(r, "index of tetrahedron record", c, eleBase, "tetrahedron", "");
      for (std::int64_t k = 0; k < corners; ++k) {
        const std::int64_t v = r.integer({"vertex of tetrahedron", std::uint64_t(eleBase + c)}, base, base + points - 1);
        if (k < 4) m.cells[std::size_t(c) * 4 + std::size_t(k)] = std::uint32_t(v - base);
      }
      for (std::int64_t a = 0; a < attributes; ++a) r.real({"attribute of tetrahedron", std::uint64_t(eleBase + c)});
      r.endOfLine();
    }
    if (!r.atEnd()) r.fail("unexpected data after the last of " + std::to_string(n) + " tetrahedra (is the count right?)");
  }
  finalizeMesh(m, eleSource);
  m.label = nodeSource;
  return m;
}

}  // namespace umvr
