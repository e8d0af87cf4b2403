// .vtu through the VTK module, then the suite's own steps: cells through assembleCells, the
// scalar chosen and made one value per vertex, finalizeMesh.
#include <cmath>
#include <fstream>

#include "cell_split.h"
#include "error.h"
#include "mesh_io.h"
#include "module_loader.h"
#include "vtu_module.h"

namespace umvr {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

// Refuse what is plainly no .vtu before VTK sees it: VTK's messages for these are obscure.
void sniff(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw inputError(path, 0, "cannot open the file");
  std::string head(512, '\0');
  f.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(f.gcount()));
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  const std::size_t start = head.find_first_not_of(" \t\r\n");
  if (start == std::string::npos) throw inputError(path, 0, "the file is empty");
  if (head.compare(start, 5, "# vtk") == 0)
    throw inputError(path, 0, "this is a legacy VTK file, not VTK XML: give it the extension .vtk");
  if (head[start] != '<') throw inputError(path, 0, "not a VTK XML file (it does not start with '<')");
  const std::size_t type = head.find("type=\"");
  if (type != std::string::npos && head.compare(type, 22, "type=\"UnstructuredGrid") != 0)
    throw inputError(path, 0, "a VTK XML file of " + head.substr(type, head.find('"', type + 6) + 1 - type) +
                                  "; only UnstructuredGrid (.vtu) is read");
}

// One value per vertex: the magnitude of a vector; for cell data, the average of the cells
// around the vertex weighted by their volume (by count where they all have none).
std::vector<double> pointField(const VtuData& d, const Mesh& mesh, const std::vector<std::uint64_t>& sourceCell,
                               const std::string& path) {
  const VtuArray& a = d.scalar;
  const std::size_t tuples = a.cellData ? d.cells.size() : mesh.points.size();
  if (a.components < 1 || a.values.size() != tuples * std::size_t(a.components))
    throw inputError(path, 0, "array '" + a.name + "' has " + std::to_string(a.values.size()) + " values, not " +
                                  std::to_string(tuples) + " tuples of " + std::to_string(a.components));
  std::vector<double> value(tuples);
  for (std::size_t t = 0; t < tuples; ++t) {
    double sum = 0;
    for (int k = 0; k < a.components; ++k) {
      const double v = a.values[t * std::size_t(a.components) + std::size_t(k)];
      sum += a.components == 1 ? v : v * v;
    }
    value[t] = a.components == 1 ? sum : std::sqrt(sum);
  }
  if (!a.cellData) return value;
  std::vector<double> volume(d.cells.size(), 0.0);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) volume[sourceCell[c]] += std::abs(cellVolume(mesh, c));
  std::vector<double> weighted(mesh.points.size(), 0.0), weight(mesh.points.size(), 0.0), plain(mesh.points.size(), 0.0),
      count(mesh.points.size(), 0.0);
  for (std::size_t c = 0; c < d.cells.size(); ++c)
    for (std::uint64_t k = d.cells.offsets[c]; k < d.cells.offsets[c + 1]; ++k) {
      const std::uint32_t v = d.cells.ids[k];
      // A repeated id counts its cell once.
      bool seen = false;
      for (std::uint64_t j = d.cells.offsets[c]; j < k && !seen; ++j) seen = d.cells.ids[j] == v;
      if (seen) continue;
      weighted[v] += volume[c] * value[c], weight[v] += volume[c];
      plain[v] += value[c], count[v] += 1;
    }
  std::vector<double> out(mesh.points.size(), 0.0);
  for (std::size_t v = 0; v < out.size(); ++v)
    out[v] = weight[v] > 0 ? weighted[v] / weight[v] : count[v] > 0 ? plain[v] / count[v] : 0.0;
  return out;
}

std::string scalarNote(const VtuData& d) {
  const VtuArray& a = d.scalar;
  std::string s = std::string(a.cellData ? "cell" : "point") + " array '" + a.name + "'";
  if (a.components > 1) s += ", magnitude of its " + std::to_string(a.components) + " components";
  if (a.cellData) s += ", volume-weighted average of the cells around each vertex";
  return s + " (point arrays: " + joined(d.pointArrays) + "; cell arrays: " + joined(d.cellArrays) + ")";
}

}  // namespace

Mesh loadVtu(const std::string& path, const std::string& scalarName) {
#ifndef UMVR_HAVE_VTK
  (void)scalarName;
  throw inputError(path, 0, "this umvr was built without VTK, which reads .vtu files: install libvtk9-dev and "
                            "rebuild, or convert the file to legacy .vtk");
#else
  sniff(path);
  const auto read = reinterpret_cast<ReadVtuFunction>(moduleSymbol("umvr_vtu", kReadVtuSymbol, path));
  VtuData d;
  read(path.c_str(), scalarName.c_str(), &d);
  if (!d.error.empty()) throw inputError(path, 0, d.error);
  if (d.cells.size() == 0) throw inputError(path, 0, "mesh has no cells");
  if (d.scalar.name.empty() && d.scalar.values.empty()) {
    if (!scalarName.empty())
      throw inputError(path, 0, "no point or cell array named '" + scalarName + "' (point arrays: " +
                                    joined(d.pointArrays) + "; cell arrays: " + joined(d.cellArrays) + ")");
    throw inputError(path, 0, "no point or cell data array to use as the scalar");
  }
  Mesh mesh;
  mesh.points = std::move(d.points);
  std::vector<std::uint64_t> sourceCell;
  assembleCells(mesh, d.cells, path, &sourceCell);
  mesh.scalars = pointField(d, mesh, sourceCell, path);
  mesh.scalarNote = scalarNote(d);
  finalizeMesh(mesh, path);
  mesh.label = path;
  return mesh;
#endif
}

}  // namespace umvr

#ifdef UMVR_HAVE_VTK
// Read by LeakSanitizer in the sanitized builds (make test-asan, make fuzz); never called
// otherwise. VTK 9.1 (Debian 12) leaks on its XML reader's failure paths: the array iterator
// of vtkXMLReader::ReadArrayValues when a Points array has 2 components, the cell-type array
// when "types" is too short (tests/data/bad/vtu_points_two_components.vtu,
// vtu_types_not_numbers.vtu, found by fuzz_vtu); a few hundred bytes per refused file. VTK is
// built without frame pointers, so the recorded stack of an allocation VTK makes stops inside
// VTK: these name VTK's libraries, and what umvr's own code allocates is still checked.
extern "C" __attribute__((used)) const char* __lsan_default_suppressions() {
  return "leak:libvtkCommonCore\nleak:libvtkCommonDataModel\nleak:libvtkIOXML\n";
}
// Without the table of suppressions used, which would add lines to umvr's one-line errors.
extern "C" __attribute__((used)) const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif
