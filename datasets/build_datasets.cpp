#include "build_datasets.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>

#include "../algorithms/common/data_files.h"
#include "../algorithms/common/error.h"
#include "../algorithms/common/mesh_info.h"
#include "../algorithms/common/mesh_io.h"
#include "manifest.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

nlohmann::json readIndex(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();  // a damaged index only means everything is rebuilt
  }
}

// Whether the index holds a build of `s` from its real raw files (no stand-in) by this
// converter from the same manifest entry, and its file is still there.
bool keptRealBuild(const nlohmann::json& index, const DatasetRecipe& s, const std::string& outDir) {
  if (!index.contains(s.name) || !index[s.name].is_object()) return false;
  const nlohmann::json& built = index[s.name];
  const nlohmann::json recipe = built.value("recipe", nlohmann::json::object());
  const nlohmann::json sources = recipe.value("sources", nlohmann::json::array());
  const bool allFound = !sources.empty() && std::none_of(sources.begin(), sources.end(),
                                                         [](const nlohmann::json& v) { return v.is_null(); });
  return !built.value("standin", true) && allFound && recipe.value("converterVersion", -1) == kConverterVersion &&
         recipe.value("entry", nlohmann::json()) == s.entry &&
         fs::exists(fs::path(outDir) / built.value("file", std::string("-")));
}

}  // namespace

int buildDatasets(const std::string& manifestPath, const std::string& outDir, const BuildOptions& options) {
  const std::vector<DatasetRecipe> specs = loadManifest(manifestPath);
  for (const auto& o : options.only) {
    bool known = false;
    for (const auto& s : specs) known |= s.name == o;
    if (!known) throw InputError("--only: no dataset '" + o + "' in " + manifestPath);
  }
  fs::create_directories(outDir);
  const fs::path indexPath = fs::path(outDir) / "index.json";
  nlohmann::json index = readIndex(indexPath);
  if (!index.is_object()) index = nlohmann::json::object();
  int failures = 0;
  for (const DatasetRecipe& s : specs) {
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), s.name) == options.only.end())
      continue;
    try {
      std::vector<std::string> paths;
      std::string missing;
      std::vector<const SourceFile*> notFound;
      nlohmann::json found = nlohmann::json::array();
      for (const SourceFile& f : s.sources) {
        const std::optional<std::string> p = findRawFile(f.path, f.sha256);
        paths.push_back(p.value_or(""));
        found.push_back(p ? nlohmann::json(f.sha256) : nlohmann::json(nullptr));
        if (!p) notFound.push_back(&f), missing += (missing.empty() ? "" : ", ") + f.path;
      }
      // A build from the real data stays when its raw files are only out of reach now (a shell
      // without $UMVR_DATA_DIR): they passed their sha256 when it was made, and a stand-in
      // must never replace it.
      if (!missing.empty() && keptRealBuild(index, s, outDir)) {
        std::fprintf(options.log, "umvr-data: %s: up to date (%s, built from the raw files, which are not found now)\n",
                     s.name.c_str(), index[s.name]["file"].get<std::string>().c_str());
        continue;
      }
      for (const SourceFile* f : notFound)
        std::fprintf(stderr, "umvr-data: %s: source %s not found (looked in $UMVR_DATA_DIR, %s and %s); public copy: %s\n",
                     s.name.c_str(), f->path.c_str(), defaultRawDataDir().c_str(), downloadCacheDir().c_str(),
                     f->url.empty() ? "none known" : f->url.c_str());
      if (!missing.empty() && !options.standinsAllowed)
        throw InputError("raw data missing (" + missing +
                         "): run `make datasets` to download it, or put the files under $UMVR_DATA_DIR");
      if (!missing.empty())
        std::fprintf(stderr, "umvr-data: %s: using the generated stand-in %s-standin\n", s.name.c_str(), s.name.c_str());
      const nlohmann::json recipe = {{"converterVersion", kConverterVersion}, {"entry", s.entry}, {"sources", found}};
      if (index.contains(s.name) && index[s.name].value("recipe", nlohmann::json()) == recipe &&
          fs::exists(fs::path(outDir) / index[s.name].value("file", std::string("-")))) {
        std::fprintf(options.log, "umvr-data: %s: up to date (%s)\n", s.name.c_str(),
                     index[s.name]["file"].get<std::string>().c_str());
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      BuiltDataset b = buildDataset(s, paths);
      const std::string file = b.fileStem + ".vtk";
      writeVtk(b.mesh, (fs::path(outDir) / file).string(), true, b.scalarName);
      // Drop the other variant (a stand-in superseded by the real data, or the reverse).
      const std::string other = b.standin ? s.name + ".vtk" : s.name + "-standin.vtk";
      if (s.conversion != "delta-standin") fs::remove(fs::path(outDir) / other);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const MeshInfo info = computeMeshInfo(b.mesh);
      index[s.name] = {{"file", file},
                       {"label", b.fileStem},
                       {"standin", b.standin},
                       {"scalar", b.scalarName},
                       {"vertices", info.vertices},
                       {"cells", info.tets + info.hexes},
                       {"boundaryFaces", info.boundaryFaces},
                       {"buildSeconds", seconds},
                       {"recipe", recipe}};
      writeBytesAtomic(indexPath.string(), index.dump(2) + "\n");
      std::fprintf(options.log, "umvr-data: %s: wrote %s%s (%llu vertices, %llu cells, %llu boundary faces, %.1f s)\n",
                   s.name.c_str(), file.c_str(), b.standin ? " [STAND-IN]" : "", (unsigned long long)info.vertices,
                   (unsigned long long)(info.tets + info.hexes), (unsigned long long)info.boundaryFaces, seconds);
    } catch (const InputError& e) {
      std::fprintf(stderr, "umvr-data: %s: FAILED: %s\n", s.name.c_str(), e.what());
      ++failures;
    }
  }
  return failures;
}

}  // namespace umvr
