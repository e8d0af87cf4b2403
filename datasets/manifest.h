// datasets/manifest.json: what each dataset is made from and how (ARCHITECTURE.md §6), and the
// conversion itself. Raw files are located by the caller (data_files.h); a dataset whose
// sources are missing is built as a generated stand-in of the same size and named
// `<name>-standin`.
#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "../algorithms/common/mesh.h"

namespace umvr {

// Bump when a conversion changes its output, so `make datasets` rebuilds.
inline constexpr int kConverterVersion = 2;

struct SourceFile {
  std::string path;    // relative to the raw data folder
  std::string sha256;
  std::string url;     // public origin: where `umvr-data fetch` downloads it from
  std::uint64_t bytes = 0;  // 0 = not recorded
};

struct DatasetRecipe {
  std::string name;
  std::vector<SourceFile> sources;
  std::string conversion;        // plot3d | off-red | delta-standin
  std::string split = "tet5";    // plot3d: tet5 | hex
  std::string scalar;            // plot3d scalar (density, velocity); VTK array name
  int levels = 0;                // off-red: subdivision levels
  std::array<int, 3> dims{};     // grid vertices of the stand-in (and of delta-standin)
  Vec3 standinLo{0, 0, 0}, standinHi{1, 1, 1};
  nlohmann::json entry;          // the manifest entry as written (part of the recipe)
};

std::vector<DatasetRecipe> loadManifest(const std::string& path);

struct BuiltDataset {
  Mesh mesh;
  bool standin = false;
  std::string fileStem;  // name or name-standin
  std::string scalarName;
};

// sourcePaths[i] is the verified path of spec.sources[i], or empty when it is missing; any
// missing source makes the result a stand-in.
BuiltDataset buildDataset(const DatasetRecipe& spec, const std::vector<std::string>& sourcePaths);

}  // namespace umvr
