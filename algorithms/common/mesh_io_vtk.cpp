// Legacy VTK UNSTRUCTURED_GRID (file format versions 2.0 to 5.1), ASCII or BINARY. BINARY
// data is big-endian and follows the keyword line's newline. Cell types 10 (tetra), 12
// (hexahedron), 13 (wedge) and 14 (pyramid), in any mix, go through assembleCells.
// Point arrays come from SCALARS and FIELD sections under POINT_DATA; every other section
// is read over (and so still validated) and dropped.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <vector>

#include "cell_split.h"
#include "error.h"
#include "mesh_io.h"
#include "text_reader.h"

namespace umvr {
namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = char(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

struct DataType {
  int bytes = 0;  // 0: not a supported type
  bool integer = false, isSigned = true, isFloat = false;
};

DataType dataType(std::string_view name) {
  const std::string t = upper(name);
  if (t == "FLOAT") return {4, false, true, true};
  if (t == "DOUBLE") return {8, false, true, false};
  if (t == "CHAR" || t == "VTKTYPEINT8") return {1, true, true, false};
  if (t == "UNSIGNED_CHAR" || t == "VTKTYPEUINT8") return {1, true, false, false};
  if (t == "SHORT" || t == "VTKTYPEINT16") return {2, true, true, false};
  if (t == "UNSIGNED_SHORT" || t == "VTKTYPEUINT16") return {2, true, false, false};
  if (t == "INT" || t == "VTKTYPEINT32" || t == "VTKIDTYPE") return {4, true, true, false};
  if (t == "UNSIGNED_INT" || t == "VTKTYPEUINT32") return {4, true, false, false};
  if (t == "LONG" || t == "VTKTYPEINT64") return {8, true, true, false};
  if (t == "UNSIGNED_LONG" || t == "VTKTYPEUINT64") return {8, true, false, false};
  return {};
}

class VtkParser {
 public:
  VtkParser(std::string_view data, const std::string& source, const std::string& scalarName)
      : r_(data, source), wanted_(scalarName) {}
  Mesh parse();

 private:
  // Read `count` values of the named type; sink(i, value) may call r_.fail().
  // `lineDone`: the keyword line's newline was already consumed (binary data starts here).
  template <class Sink>
  void values(std::uint64_t count, std::string_view typeName, const io::What& what, Sink&& sink,
              bool lineDone = false);
  void skipValues(std::uint64_t count, std::string_view typeName, const io::What& what, bool lineDone = false) {
    values(count, typeName, what, [](std::uint64_t, double) {}, lineDone);
  }
  std::uint64_t count(const io::What& what) { return std::uint64_t(r_.integer(what, 0, 0xffffffffll)); }
  void points();
  void cellsLegacy();
  void cellsOffsets();
  void cellTypes();
  void attributeSection(std::string_view keyword);
  void pointArray(std::string_view name, std::uint64_t components, std::uint64_t tuples, std::string_view type,
                  bool lineDone = false);
  void metadata();
  void dataLineEnd() {
    if (binary_) r_.endOfLine();
  }

  io::TextReader r_;
  std::string wanted_;
  bool binary_ = false;
  int version_ = 0;  // major * 10 + minor
  Mesh m_;
  bool havePoints_ = false, haveCells_ = false, haveTypes_ = false;
  std::vector<std::uint32_t> cellSizes_;  // vertices per cell, from CELLS
  std::vector<std::uint8_t> types_;
  enum class Target { None, Points, Cells } target_ = Target::None;
  std::uint64_t attributeCount_ = 0;
  std::vector<std::string> pointArrays_;  // names seen, for the error message
  bool haveScalar_ = false;
};

template <class Sink>
void VtkParser::values(std::uint64_t n, std::string_view typeName, const io::What& what, Sink&& sink, bool lineDone) {
  const DataType t = dataType(typeName);
  if (!t.bytes) r_.fail("unsupported data type '" + std::string(typeName.substr(0, 40)) + "' for " + what.str());
  if (!lineDone) dataLineEnd();
  if (binary_) {
    std::uint64_t bytes = 0;
    if (__builtin_mul_overflow(n, std::uint64_t(t.bytes), &bytes)) r_.fail(what.str() + ": count too large");
    const std::size_t start = r_.offset();
    const char* p = r_.binary(bytes, what);
    for (std::uint64_t i = 0; i < n; ++i, p += t.bytes) {
      double v;
      if (t.isFloat) v = io::loadBigF32(p);
      else if (!t.integer) v = io::loadBigF64(p);
      else {
        std::uint64_t u = 0;
        for (int b = 0; b < t.bytes; ++b) u = u << 8 | static_cast<unsigned char>(p[b]);
        if (t.isSigned && t.bytes < 8 && (u >> (t.bytes * 8 - 1)) & 1) u |= ~std::uint64_t(0) << (t.bytes * 8);
        v = t.isSigned ? double(std::int64_t(u)) : double(u);
      }
      r_.markBinaryOffset(start + std::size_t(i) * std::size_t(t.bytes));
      sink(i, v);
    }
    return;
  }
  r_.requireTokens(n, 1, what);
  for (std::uint64_t i = 0; i < n; ++i) {
    const io::What w{what.text, i};
    sink(i, t.integer ? double(r_.integer(w, INT64_MIN, INT64_MAX)) : r_.real(w));
  }
}

void VtkParser::points() {
  if (havePoints_) r_.fail("a second POINTS section");
  const std::uint64_t n = count("point count");
  if (n == 0) r_.fail("POINTS 0: the mesh has no points");
  const std::string_view type = r_.token("point data type");
  if (!dataType(type).bytes || dataType(type).integer)
    r_.fail("POINTS data type '" + std::string(type.substr(0, 40)) + "' (expected float or double)");
  // Check the size before allocating: each point takes at least 3 bytes in binary, 6 in text.
  if (binary_ ? n * 3 * std::uint64_t(dataType(type).bytes) > r_.remaining() + 1 : 3 * n > (r_.remaining() + 1) / 2)
    r_.fail("POINTS " + std::to_string(n) + " cannot fit in the " + std::to_string(r_.remaining()) +
            " bytes left in the file");
  m_.points.resize(n);
  values(3 * n, type, "point coordinate", [&](std::uint64_t i, double v) {
    if (!std::isfinite(v)) r_.fail("coordinate of point " + std::to_string(i / 3) + " is not finite");
    Vec3& p = m_.points[i / 3];
    if (i % 3 == 0) p.x = v;
    else if (i % 3 == 1) p.y = v;
    else p.z = v;
  });
  havePoints_ = true;
}

void VtkParser::cellsLegacy() {
  const std::uint64_t n = count("cell count");
  const std::uint64_t size = count("cell list size");
  if (!havePoints_) r_.fail("CELLS before POINTS");
  if (n == 0) r_.fail("CELLS 0: the mesh has no cells");
  if (size < 2 * n) r_.fail("CELLS list size " + std::to_string(size) + " is too small for " + std::to_string(n) + " cells");
  if (binary_ ? size * 4 > r_.remaining() + 1 : size > (r_.remaining() + 1) / 2)
    r_.fail("CELLS " + std::to_string(n) + " " + std::to_string(size) + " cannot fit in the " +
            std::to_string(r_.remaining()) + " bytes left in the file");
  cellSizes_.reserve(n);
  m_.cells.reserve(size - n);
  std::uint64_t left = 0;  // indices still to read for the current cell
  const std::uint64_t points = m_.points.size();
  values(size, "int", "cell list entry", [&](std::uint64_t, double v) {
    if (left == 0) {
      if (cellSizes_.size() == n)
        r_.fail("CELLS list size " + std::to_string(size) + " is larger than its " + std::to_string(n) + " cells use");
      if (v < 1 || v > 64) r_.fail("cell " + std::to_string(cellSizes_.size()) + " has " + std::to_string(std::int64_t(v)) +
                " vertices (a tetrahedron has 4, a hexahedron 8)");
      cellSizes_.push_back(std::uint32_t(v));
      left = std::uint64_t(v);
      return;
    }
    if (v < 0 || v >= double(points))
      r_.fail("cell " + std::to_string(cellSizes_.size() - 1) + " refers to point " + std::to_string(std::int64_t(v)) +
              " but there are " + std::to_string(points) + " points");
    m_.cells.push_back(std::uint32_t(v));
    --left;
  });
  if (left != 0 || cellSizes_.size() != n)
    r_.fail("CELLS list size " + std::to_string(size) + " does not match its " + std::to_string(n) + " cells");
  haveCells_ = true;
}

// Version 5.x: "CELLS nOffsets nConnectivity", then OFFSETS and CONNECTIVITY arrays.
void VtkParser::cellsOffsets() {
  const std::uint64_t nOffsets = count("offset count");
  const std::uint64_t nConn = count("connectivity size");
  if (!havePoints_) r_.fail("CELLS before POINTS");
  if (nOffsets < 2) r_.fail("CELLS with " + std::to_string(nOffsets) + " offsets: the mesh has no cells");
  if (upper(r_.token("OFFSETS")) != "OFFSETS") r_.fail("expected OFFSETS after CELLS");
  const std::string_view offType = r_.token("offset data type");
  if (!dataType(offType).integer) r_.fail("OFFSETS must have an integer type");
  if (binary_ ? nOffsets * std::uint64_t(dataType(offType).bytes) > r_.remaining() : nOffsets > (r_.remaining() + 1) / 2)
    r_.fail("OFFSETS " + std::to_string(nOffsets) + " cannot fit in the bytes left in the file");
  std::uint64_t previous = 0;
  cellSizes_.reserve(nOffsets - 1);
  values(nOffsets, offType, "offset", [&](std::uint64_t i, double v) {
    if (i == 0 && v != 0) r_.fail("the first offset is " + std::to_string(std::int64_t(v)) + ", not 0");
    if (v < double(previous) || v > double(nConn))
      r_.fail("offset " + std::to_string(i) + " is not in " + std::to_string(previous) + ".." + std::to_string(nConn));
    if (i > 0) {
      if (v - double(previous) > 64) r_.fail("cell " + std::to_string(i - 1) + " has more than 64 vertices");
      cellSizes_.push_back(std::uint32_t(v - double(previous)));
    }
    previous = std::uint64_t(v);
  });
  if (previous != nConn) r_.fail("the last offset " + std::to_string(previous) + " is not the connectivity size " + std::to_string(nConn));
  if (upper(r_.token("CONNECTIVITY")) != "CONNECTIVITY") r_.fail("expected CONNECTIVITY after OFFSETS");
  const std::string_view connType = r_.token("connectivity data type");
  if (!dataType(connType).integer) r_.fail("CONNECTIVITY must have an integer type");
  if (binary_ ? nConn * std::uint64_t(dataType(connType).bytes) > r_.remaining() : nConn > (r_.remaining() + 1) / 2)
    r_.fail("CONNECTIVITY " + std::to_string(nConn) + " cannot fit in the bytes left in the file");
  m_.cells.reserve(nConn);
  const std::uint64_t points = m_.points.size();
  values(nConn, connType, "connectivity entry", [&](std::uint64_t i, double v) {
    if (v < 0 || v >= double(points))
      r_.fail("connectivity entry " + std::to_string(i) + " refers to point " + std::to_string(std::int64_t(v)) +
              " but there are " + std::to_string(points) + " points");
    m_.cells.push_back(std::uint32_t(v));
  });
  haveCells_ = true;
}

void VtkParser::cellTypes() {
  const std::uint64_t n = count("cell type count");
  if (!haveCells_) r_.fail("CELL_TYPES before CELLS");
  if (n != cellSizes_.size())
    r_.fail("CELL_TYPES " + std::to_string(n) + " does not match the " + std::to_string(cellSizes_.size()) + " CELLS");
  types_.reserve(n);
  values(n, "int", "cell type", [&](std::uint64_t i, double v) {
    const std::string cell = "cell " + std::to_string(i);
    const int ids = v == 10 ? 4 : v == 12 ? 8 : v == 13 ? 6 : v == 14 ? 5 : 0;
    if (ids == 0)
      r_.fail(cell + " has VTK type " + std::to_string(std::int64_t(v)) +
              "; supported: 10 (tetra), 12 (hexahedron), 13 (wedge), 14 (pyramid)");
    if (cellSizes_[i] != std::uint32_t(ids))
      r_.fail(cell + " has type " + std::to_string(int(v)) + " but " + std::to_string(cellSizes_[i]) + " vertices");
    types_.push_back(std::uint8_t(v));
  });
  haveTypes_ = true;
}

void VtkParser::pointArray(std::string_view name, std::uint64_t components, std::uint64_t tuples, std::string_view type,
                           bool lineDone) {
  std::string n(name);
  pointArrays_.push_back(n);
  const bool chosen = !haveScalar_ && components == 1 && (wanted_.empty() || wanted_ == n);
  if (!wanted_.empty() && wanted_ == n && components != 1)
    r_.fail("point array '" + n + "' has " + std::to_string(components) + " components; --scalar needs a 1-component array");
  std::uint64_t total = 0;
  if (__builtin_mul_overflow(components, tuples, &total)) r_.fail("array '" + n + "' is too large");
  if (!chosen) return skipValues(total, type, "value of array '" + n + "'", lineDone);
  if (!dataType(type).bytes) r_.fail("unsupported data type '" + std::string(type.substr(0, 40)) + "'");
  std::vector<double> s;
  // The count was checked against the points, so this allocation is bounded by the file.
  s.resize(tuples);
  const std::string what = "value of point array '" + n + "'";
  values(total, type, what, [&](std::uint64_t i, double v) {
    if (!std::isfinite(v)) r_.fail("value " + std::to_string(i) + " of point array '" + n + "' is not finite");
    s[i] = v;
  }, lineDone);
  m_.scalars = std::move(s);
  haveScalar_ = true;
}

void VtkParser::attributeSection(std::string_view keyword) {
  const std::string k = upper(keyword);
  if (target_ == Target::None) r_.fail(k + " outside POINT_DATA or CELL_DATA");
  const std::uint64_t n = attributeCount_;
  const bool onPoints = target_ == Target::Points;
  if (k == "SCALARS") {
    const std::string_view name = r_.token("array name");
    const std::string_view type = r_.token("data type");
    std::uint64_t comps = 1;
    // The component count and the LOOKUP_TABLE line are both optional in practice.
    if (!r_.peekTokenOnLine().empty()) comps = std::uint64_t(r_.integer("component count", 1, 4));
    bool lineDone = false;
    if (binary_) {
      r_.endOfLine();
      lineDone = true;
    }
    if (upper(r_.peekToken()) == "LOOKUP_TABLE") {
      r_.token("LOOKUP_TABLE");
      r_.token("lookup table name");
      lineDone = false;
    }
    if (onPoints) return pointArray(name, comps, n, type, lineDone);
    return skipValues(comps * n, type, "value of cell array", lineDone);
  }
  if (k == "FIELD") {
    r_.token("field name");
    const std::uint64_t arrays = count("array count");
    for (std::uint64_t a = 0; a < arrays; ++a) {
      const std::string_view name = r_.token("array name");
      const std::uint64_t comps = std::uint64_t(r_.integer("component count", 1, 1 << 20));
      const std::uint64_t tuples = count("tuple count");
      const std::string_view type = r_.token("data type");
      if (upper(name) == "METADATA") r_.fail("unexpected METADATA in FIELD");
      if (onPoints && tuples == n) {
        pointArray(name, comps, tuples, type);
      } else {
        if (onPoints && tuples != n)
          r_.fail("FIELD array '" + std::string(name.substr(0, 40)) + "' has " + std::to_string(tuples) +
                  " tuples but POINT_DATA has " + std::to_string(n));
        skipValues(comps * tuples, type, "value of field array");
      }
      if (upper(r_.peekToken()) == "METADATA") {
        r_.token("METADATA");
        metadata();
      }
    }
    return;
  }
  if (k == "VECTORS" || k == "NORMALS" || k == "TENSORS") {
    r_.token("array name");
    const std::string_view type = r_.token("data type");
    return skipValues((k == "TENSORS" ? 9 : 3) * n, type, "value of " + k);
  }
  if (k == "TEXTURE_COORDINATES") {
    r_.token("array name");
    const std::uint64_t dim = std::uint64_t(r_.integer("dimension", 1, 3));
    const std::string_view type = r_.token("data type");
    return skipValues(dim * n, type, "texture coordinate");
  }
  if (k == "COLOR_SCALARS") {
    r_.token("array name");
    const std::uint64_t comps = std::uint64_t(r_.integer("component count", 1, 4));
    return skipValues(comps * n, binary_ ? "unsigned_char" : "float", "colour value");
  }
  if (k == "LOOKUP_TABLE") {
    r_.token("table name");
    const std::uint64_t size = count("table size");
    return skipValues(4 * size, binary_ ? "unsigned_char" : "float", "lookup table value");
  }
  r_.fail("unknown section '" + std::string(keyword.substr(0, 40)) + "'");
}

// METADATA blocks (VTK 8.1+) end at an empty line.
void VtkParser::metadata() {
  r_.endOfLine();
  while (r_.remaining() > 0) {
    const std::string_view l = r_.line();
    if (l.find_first_not_of(" \t") == std::string_view::npos) return;
  }
}

Mesh VtkParser::parse() {
  if (r_.remaining() == 0) r_.fail("empty file");
  const std::string_view header = r_.line();
  const std::string_view magic = "# vtk DataFile Version ";
  if (header.substr(0, magic.size()) != magic)
    r_.fail("not a legacy VTK file (the first line must start with '# vtk DataFile Version')");
  {
    const std::string_view v = header.substr(magic.size());
    int major = 0, minor = 0;
    const auto r1 = std::from_chars(v.data(), v.data() + v.size(), major);
    if (r1.ec != std::errc() || r1.ptr == v.data() + v.size() || *r1.ptr != '.')
      r_.fail("cannot read the file format version '" + std::string(v.substr(0, 20)) + "'");
    const auto r2 = std::from_chars(r1.ptr + 1, v.data() + v.size(), minor);
    if (r2.ec != std::errc() || major < 1 || major > 5 || minor < 0 || minor > 9)
      r_.fail("unsupported file format version '" + std::string(v.substr(0, 20)) + "'");
    version_ = major * 10 + minor;
  }
  if (r_.remaining() == 0) r_.fail("truncated after the header line");
  r_.line();  // title
  const std::string format = upper(r_.token("ASCII or BINARY"));
  if (format == "BINARY") binary_ = true;
  else if (format != "ASCII") r_.fail("expected ASCII or BINARY, got '" + format.substr(0, 40) + "'");
  if (upper(r_.token("DATASET")) != "DATASET") r_.fail("expected DATASET");
  const std::string dataset = upper(r_.token("dataset type"));
  if (dataset != "UNSTRUCTURED_GRID")
    r_.fail("DATASET " + dataset.substr(0, 40) + " is not supported (only UNSTRUCTURED_GRID)");
  while (!r_.atEnd()) {
    const std::string_view keyword = r_.token("section keyword");
    const std::string k = upper(keyword);
    if (k == "POINTS") {
      points();
    } else if (k == "CELLS") {
      if (haveCells_) r_.fail("a second CELLS section");
      if (version_ >= 50) cellsOffsets();
      else cellsLegacy();
    } else if (k == "CELL_TYPES") {
      if (haveTypes_) r_.fail("a second CELL_TYPES section");
      cellTypes();
    } else if (k == "POINT_DATA" || k == "CELL_DATA") {
      attributeCount_ = count("attribute count");
      if (k == "POINT_DATA") {
        if (!havePoints_) r_.fail("POINT_DATA before POINTS");
        if (attributeCount_ != m_.points.size())
          r_.fail("POINT_DATA " + std::to_string(attributeCount_) + " does not match the " +
                  std::to_string(m_.points.size()) + " points");
        target_ = Target::Points;
      } else {
        if (!haveCells_) r_.fail("CELL_DATA before CELLS");
        if (attributeCount_ != cellSizes_.size())
          r_.fail("CELL_DATA " + std::to_string(attributeCount_) + " does not match the " +
                  std::to_string(cellSizes_.size()) + " cells");
        target_ = Target::Cells;
      }
    } else if (k == "METADATA") {
      metadata();
    } else if (k == "FIELD" && target_ == Target::None) {
      // Dataset-level field data (TIME, CYCLE, ...): not per point, read over it.
      target_ = Target::Cells;
      attributeCount_ = 0;
      r_.token("field name");
      const std::uint64_t arrays = count("array count");
      for (std::uint64_t a = 0; a < arrays; ++a) {
        r_.token("array name");
        const std::uint64_t comps = std::uint64_t(r_.integer("component count", 1, 1 << 20));
        const std::uint64_t tuples = count("tuple count");
        const std::string_view type = r_.token("data type");
        skipValues(comps * tuples, type, "value of field array");
        if (upper(r_.peekToken()) == "METADATA") {
        r_.token("METADATA");
        metadata();
      }
      }
      target_ = Target::None;
    } else {
      attributeSection(keyword);
    }
  }
  if (!havePoints_) r_.fail("no POINTS section");
  if (!haveCells_) r_.fail("no CELLS section");
  if (!haveTypes_) r_.fail("no CELL_TYPES section");
  if (!haveScalar_) {
    const std::string& src = r_.source();
    if (!wanted_.empty()) {
      std::string names;
      for (const std::string& a : pointArrays_) names += (names.empty() ? "" : ", ") + a;
      throw inputError(src, 0, "no 1-component point array named '" + wanted_ + "' (point arrays: " +
                                   (names.empty() ? "none" : names) + ")");
    }
    throw inputError(src, 0, "no 1-component point array (SCALARS or FIELD under POINT_DATA) to use as the scalar");
  }
  CellList cells;
  cells.types = std::move(types_);
  cells.offsets.reserve(cellSizes_.size() + 1);
  for (std::uint32_t size : cellSizes_) cells.offsets.push_back(cells.offsets.back() + size);
  cells.ids = std::move(m_.cells);
  assembleCells(m_, cells, r_.source());
  finalizeMesh(m_, r_.source());
  m_.label = r_.source();
  return std::move(m_);
}

}  // namespace

Mesh parseVtk(std::string_view data, const std::string& source, const std::string& scalarName) {
  return VtkParser(data, source, scalarName).parse();
}

}  // namespace umvr
