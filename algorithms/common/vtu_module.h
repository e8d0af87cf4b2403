// The boundary between umvr and the shared module that reads .vtu files with VTK
// (vtu_module.cpp, built only when VTK is found). umvr loads the module on first use
// (module_loader.h), so VTK's libraries cost nothing to any run that reads no .vtu.
#pragma once
#include <string>
#include <vector>

#include "cell_split.h"
#include "vec.h"

namespace umvr {

// One data array of the file, as doubles: tuples * components values.
struct VtuArray {
  std::string name;
  bool cellData = false;
  int components = 0;
  std::vector<double> values;
};

struct VtuData {
  std::vector<Vec3> points;
  CellList cells;
  VtuArray scalar;                         // the array chosen (see loadVtu in mesh_io.h)
  std::vector<std::string> pointArrays;    // every array's name, for messages and the stats
  std::vector<std::string> cellArrays;
  std::string error;                       // non-empty: why the file was refused
};

// The module's one entry point, looked up by this name.
inline constexpr const char* kReadVtuSymbol = "umvrReadVtu";
using ReadVtuFunction = void (*)(const char* path, const char* scalarName, VtuData* out);

}  // namespace umvr
