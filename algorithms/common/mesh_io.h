// Mesh loaders and writers. Every loader validates what it reads and throws InputError
// naming the file and line (text) or byte offset (binary); the result goes through
// finalizeMesh (orientation, zero-volume count, index and finiteness checks). Counts are
// checked against the file size before anything is allocated, so a corrupt header cannot
// make a loader allocate unbounded memory.
#pragma once
#include <string>
#include <string_view>

#include "mesh.h"

namespace umvr {

enum class PlotSplit { Tet5, Hex };

struct LoadOptions {
  std::string scalar;      // VTK array name / PLOT3D scalar; empty = format default
  std::string qFile;       // PLOT3D Q file (the mesh path is then the XYZ file)
  PlotSplit split = PlotSplit::Tet5;
};

// Dispatch on the extension: .off, .vtk, .node/.ele (either name), PLOT3D when qFile is set
// (or the extension is .bin/.xyz/.x with a Q file given).
Mesh loadMesh(const std::string& path, const LoadOptions& options = {});

// Tetrahedral OFF (ZSweep/HAVS/VF-Ray): "nverts ntets" on one or two lines (an optional
// leading "OFF" keyword), nverts lines "x y z s", ntets lines of four 0-based indices.
Mesh loadOff(const std::string& path);
// Legacy VTK UNSTRUCTURED_GRID, ASCII or BINARY (big-endian), versions 2.0 to 5.1, cell
// types 10, 12, 13, 14 in any mix (cell_split.h). The scalar is the point array (SCALARS or FIELD)
// named `scalarName`, or the first one-component point array when it is empty.
Mesh loadVtk(const std::string& path, const std::string& scalarName);
// VTK XML unstructured grid (.vtu: ascii, binary, appended, zlib) through VTK's own reader,
// in a module loaded on first use (vtu_module.h); cells as for loadVtk. The scalar is the
// point or cell array named `scalarName`, or the first point array (then the first cell
// array) when it is empty; vectors give their magnitude, cell data its volume-weighted
// average over the cells around each vertex (mesh.scalarNote says which and how).
Mesh loadVtu(const std::string& path, const std::string& scalarName);
// TetGen .node/.ele pair (path of either); the first node attribute is the scalar (0 when
// there is none); numbering starts at the .node file's first index (0 or 1).
Mesh loadTetgen(const std::string& path);
// PLOT3D, big-endian float32, single grid without record markers: XYZ (with or without
// IBLANK, which is read and ignored) and Q (header, 5 fields, trailing zero padding allowed).
// Scalars: "density" (default), "velocity" (|momentum| / density), "q0".."q4".
Mesh loadPlot3d(const std::string& xyzPath, const std::string& qPath, const std::string& scalar, PlotSplit split);

// The same parsers on bytes already in memory (`source` names them in errors); the fuzz
// targets call these.
Mesh parseOff(std::string_view data, const std::string& source);
Mesh parseVtk(std::string_view data, const std::string& source, const std::string& scalarName);
Mesh parseTetgen(std::string_view node, const std::string& nodeSource, std::string_view ele,
                 const std::string& eleSource);
Mesh parsePlot3d(std::string_view xyz, const std::string& xyzSource, std::string_view q, const std::string& qSource,
                 const std::string& scalar, PlotSplit split);

// Writers (atomic: temporary file, then rename). VTK writes cell type 10 or 12 and the
// scalar as POINT_DATA SCALARS `scalarName`; values are written so that they read back
// bit-identical. OFF holds tetrahedra only.
void writeOff(const Mesh& mesh, const std::string& path);
void writeVtk(const Mesh& mesh, const std::string& path, bool binary, const std::string& scalarName = "scalar");

// Write `bytes` to `path` through a temporary file in the same folder and a rename, so a
// reader never sees a partial file; InputError when it cannot be written.
void writeBytesAtomic(const std::string& path, std::string_view bytes);

}  // namespace umvr
