// Loader dispatch and the OFF / VTK writers; the parsers live in mesh_io_<format>.cpp.
#include "mesh_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "text_reader.h"

namespace umvr {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

// Shortest text that reads back to the same double.
void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendNumber(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

Mesh loadMesh(const std::string& path, const LoadOptions& o) {
  if (!o.qFile.empty()) return loadPlot3d(path, o.qFile, o.scalar.empty() ? "density" : o.scalar, o.split);
  const std::string e = lowerExtension(path);
  if (!std::filesystem::exists(path)) throw inputError(path, 0, "no such file");
  if (e == ".off") return loadOff(path);
  if (e == ".vtk") return loadVtk(path, o.scalar);
  if (e == ".vtu") return loadVtu(path, o.scalar);
  if (e == ".node" || e == ".ele") return loadTetgen(path);
  if (e == ".bin" || e == ".xyz" || e == ".x")
    throw inputError(path, 0, "looks like a PLOT3D grid: give its solution file with --q QFILE");
  throw inputError(path, 0, "unknown mesh format '" + e + "' (.off, .vtk, .vtu, .node/.ele, PLOT3D with --q)");
}

Mesh loadOff(const std::string& path) { return parseOff(io::readWholeFile(path), path); }

Mesh loadVtk(const std::string& path, const std::string& scalarName) {
  return parseVtk(io::readWholeFile(path), path, scalarName);
}

Mesh loadTetgen(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string node = std::filesystem::path(p).replace_extension(".node").string();
  const std::string ele = std::filesystem::path(p).replace_extension(".ele").string();
  const std::string nodeBytes = io::readWholeFile(node);
  const std::string eleBytes = io::readWholeFile(ele);
  Mesh m = parseTetgen(nodeBytes, node, eleBytes, ele);
  m.label = path;
  return m;
}

Mesh loadPlot3d(const std::string& xyzPath, const std::string& qPath, const std::string& scalar, PlotSplit split) {
  const std::string xyz = io::readWholeFile(xyzPath);
  const std::string q = io::readWholeFile(qPath);
  return parsePlot3d(xyz, xyzPath, q, qPath, scalar, split);
}

void writeBytesAtomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw inputError(path, 0, "cannot create the file");
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw inputError(path, 0, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw inputError(path, 0, "cannot rename the temporary file into place: " + ec.message());
  }
}

void writeOff(const Mesh& mesh, const std::string& path) {
  if (mesh.cellType != CellType::Tet) throw inputError(path, 0, "OFF holds tetrahedra only; this mesh has hexahedra");
  std::string out;
  out.reserve(mesh.points.size() * 80 + mesh.cells.size() * 8 + 32);
  appendNumber(out, std::uint64_t(mesh.points.size()));
  out += ' ';
  appendNumber(out, std::uint64_t(mesh.cellCount()));
  out += '\n';
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    for (double v : {p.x, p.y, p.z}) {
      appendNumber(out, v);
      out += ' ';
    }
    appendNumber(out, mesh.scalars[i]);
    out += '\n';
  }
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    for (int k = 0; k < 4; ++k) {
      if (k) out += ' ';
      appendNumber(out, std::uint64_t(mesh.cell(c)[k]));
    }
    out += '\n';
  }
  writeBytesAtomic(path, out);
}

void writeVtk(const Mesh& mesh, const std::string& path, bool binary, const std::string& scalarName) {
  if (scalarName.empty() || scalarName.find_first_of(" \t\r\n") != std::string::npos)
    throw inputError(path, 0, "VTK array name '" + scalarName + "' must be one word");
  std::string title = mesh.label.empty() ? std::string("umvr mesh") : mesh.label;
  std::replace_if(title.begin(), title.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  if (title.size() > 255) title.resize(255);  // the legacy format limits the header line
  const std::size_t n = mesh.points.size(), cells = mesh.cellCount();
  const int stride = mesh.stride();
  std::string out = "# vtk DataFile Version 3.0\n" + title + "\n" + (binary ? "BINARY" : "ASCII") +
                    "\nDATASET UNSTRUCTURED_GRID\nPOINTS " + std::to_string(n) + " double\n";
  out.reserve(out.size() + n * (binary ? 32 : 80) + cells * (stride + 2) * (binary ? 4 : 8) + 256);
  auto number = [&](double v, bool last) {
    if (binary) return io::appendBigF64(out, v);
    appendNumber(out, v);
    out += last ? '\n' : ' ';
  };
  auto index = [&](std::uint64_t v, bool last) {
    if (binary) return io::appendBigU32(out, std::uint32_t(v));
    appendNumber(out, v);
    out += last ? '\n' : ' ';
  };
  for (const Vec3& p : mesh.points) {
    number(p.x, false);
    number(p.y, false);
    number(p.z, true);
  }
  if (binary) out += '\n';
  out += "CELLS " + std::to_string(cells) + " " + std::to_string(cells * std::size_t(stride + 1)) + "\n";
  for (std::size_t c = 0; c < cells; ++c) {
    index(std::uint64_t(stride), false);
    for (int k = 0; k < stride; ++k) index(mesh.cell(c)[k], k + 1 == stride);
  }
  if (binary) out += '\n';
  out += "CELL_TYPES " + std::to_string(cells) + "\n";
  for (std::size_t c = 0; c < cells; ++c) index(std::uint64_t(mesh.cellType), true);
  if (binary) out += '\n';
  out += "POINT_DATA " + std::to_string(n) + "\nSCALARS " + scalarName + " double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) number(mesh.scalars[i], true);
  if (binary) out += '\n';
  writeBytesAtomic(path, out);
}

}  // namespace umvr
