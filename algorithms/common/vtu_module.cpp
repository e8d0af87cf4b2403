// The .vtu reader module: VTK's vtkXMLUnstructuredGridReader (every encoding VTK writes:
// ascii, binary, appended, raw, zlib/lz4/lzma) into plain arrays. Errors VTK reports go to a
// string window instead of stderr, and come back in VtuData::error.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <limits>

#include "vtu_module.h"

namespace {

using umvr::VtuArray;
using umvr::VtuData;

// VTK's error text ends with "ClassName (0x...): message"; keep the message lines.
std::string vtkMessage(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  while ((at = text.find("): ", at)) != std::string::npos) {
    at += 3;
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    // The pipeline's own "Algorithm ... returned failure" line only repeats the failure.
    if (line.rfind("Algorithm ", 0) != 0) out += (out.empty() ? "" : "; ") + line;
  }
  return out.empty() ? text : out;
}

VtuArray copyArray(vtkDataArray* a, bool cellData) {
  VtuArray out;
  out.name = a->GetName() ? a->GetName() : "";
  out.cellData = cellData;
  out.components = a->GetNumberOfComponents();
  const vtkIdType tuples = a->GetNumberOfTuples();
  out.values.resize(std::size_t(tuples) * std::size_t(out.components));
  for (vtkIdType t = 0; t < tuples; ++t)
    for (int k = 0; k < out.components; ++k)
      out.values[std::size_t(t) * std::size_t(out.components) + std::size_t(k)] = a->GetComponent(t, k);
  return out;
}

void read(const char* path, const std::string& wanted, VtuData& out) {
  // VTK also logs errors to stderr through vtkLogger; umvr prints its own one-line message.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<vtkStringOutputWindow> window;
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(window);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path);
  reader->Update();
  vtkOutputWindow::SetInstance(previous);
  const std::string text = window->GetOutput();
  if (text.find("ERROR") != std::string::npos) {
    out.error = "VTK's reader refused it: " + vtkMessage(text);
    return;
  }
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfPoints() == 0) {
    out.error = "no points (is it an UnstructuredGrid .vtu file?)";
    return;
  }
  const vtkIdType points = grid->GetNumberOfPoints();
  if (std::uint64_t(points) > std::numeric_limits<std::uint32_t>::max()) {
    out.error = "too many points for uint32 indices";
    return;
  }
  out.points.resize(std::size_t(points));
  for (vtkIdType i = 0; i < points; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    out.points[std::size_t(i)] = {p[0], p[1], p[2]};
  }
  const vtkIdType cells = grid->GetNumberOfCells();
  out.cells.types.reserve(std::size_t(cells));
  out.cells.offsets.reserve(std::size_t(cells) + 1);
  for (vtkIdType c = 0; c < cells; ++c) {
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    grid->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k) {
      if (ids[k] < 0 || ids[k] >= points) {
        out.error = "cell " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) + " but there are " +
                    std::to_string(points) + " points";
        return;
      }
      out.cells.ids.push_back(std::uint32_t(ids[k]));
    }
    out.cells.types.push_back(std::uint8_t(grid->GetCellType(c)));
    out.cells.offsets.push_back(out.cells.ids.size());
  }
  vtkPointData* pd = grid->GetPointData();
  vtkCellData* cd = grid->GetCellData();
  // Only numeric arrays can be a scalar; string and id arrays are listed by nothing.
  auto numeric = [](vtkFieldData* fd, int i) { return fd->GetArray(i) != nullptr && fd->GetArrayName(i) != nullptr; };
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    if (numeric(pd, i)) out.pointArrays.emplace_back(pd->GetArrayName(i));
  for (int i = 0; i < cd->GetNumberOfArrays(); ++i)
    if (numeric(cd, i)) out.cellArrays.emplace_back(cd->GetArrayName(i));
  vtkDataArray* chosen = nullptr;
  bool cellData = false;
  if (!wanted.empty()) {
    chosen = pd->GetArray(wanted.c_str());
    if (!chosen && (chosen = cd->GetArray(wanted.c_str()))) cellData = true;
  } else {
    // The first one-component point array, else the first point array, else the first cell array.
    for (int i = 0; i < pd->GetNumberOfArrays() && !chosen; ++i)
      if (numeric(pd, i) && pd->GetArray(i)->GetNumberOfComponents() == 1) chosen = pd->GetArray(i);
    for (int i = 0; i < pd->GetNumberOfArrays() && !chosen; ++i)
      if (numeric(pd, i)) chosen = pd->GetArray(i);
    for (int i = 0; i < cd->GetNumberOfArrays() && !chosen; ++i)
      if (numeric(cd, i)) chosen = cd->GetArray(i), cellData = true;
  }
  if (chosen) out.scalar = copyArray(chosen, cellData);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void umvrReadVtu(const char* path, const char* scalarName,
                                                                   umvr::VtuData* out) {
  try {
    read(path, scalarName ? scalarName : "", *out);
  } catch (const std::exception& e) {
    out->error = std::string("VTK's reader failed: ") + e.what();
  }
}
