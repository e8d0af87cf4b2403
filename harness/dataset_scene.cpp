#include "dataset_scene.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <filesystem>
#include <fstream>

#include "../algorithms/common/data_files.h"
#include "../algorithms/common/error.h"
#include "../datasets/build_datasets.h"
#include "../datasets/manifest.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

// The manifest's vector as the command line would give it: shortest round-trip digits ("1,0,0").
std::string vecText(const nlohmann::json& v) {
  std::string s;
  for (const auto& x : v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x.get<double>());
    s += (s.empty() ? "" : ",") + std::string(buf, r.ptr);
  }
  return s;
}

}  // namespace

std::string relativeToCurrentDirectory(const std::string& path) {
  std::error_code ec;
  const fs::path here = fs::current_path(ec);
  if (ec || !fs::path(path).is_absolute()) return path;
  const fs::path rel = fs::path(path).lexically_relative(here);
  if (rel.empty() || *rel.begin() == "..") return path;
  return rel.string();
}

void resolveDatasetName(SceneArgs& a, const std::string& manifestArg) {
  // A file, a path or a built-in mesh is never a dataset name.
  std::error_code ec;
  if (a.mesh.empty() || a.mesh.rfind("builtin:", 0) == 0 || fs::exists(a.mesh, ec) ||
      a.mesh.find_first_of("/.") != std::string::npos)
    return;
  const fs::path manifestPath =
      manifestArg.empty() ? fs::path(sourceDir()) / "datasets" / "manifest.json" : fs::path(manifestArg);
  if (!fs::exists(manifestPath, ec))
    throw InputError("--mesh " + a.mesh + ": no such file (and no dataset manifest at " + manifestPath.string() + ")");
  const std::vector<DatasetRecipe> recipes = loadManifest(manifestPath.string());
  const DatasetRecipe* recipe = nullptr;
  std::string names;
  for (const DatasetRecipe& r : recipes) {
    names += (names.empty() ? "" : ", ") + r.name;
    if (r.name == a.mesh) recipe = &r;
  }
  if (!recipe)
    throw InputError("--mesh " + a.mesh + ": no such file, and no dataset of that name in " + manifestPath.string() +
                     " (datasets: " + names + ")");
  if (!a.qFile.empty()) throw InputError("--q: not used with a dataset name (--mesh " + a.mesh + ")");

  // Build it (a no-op when up to date); the Delta Wing has no raw data, its stand-in is the dataset.
  const fs::path manifestDir = manifestPath.parent_path(), dataDir = manifestDir / "data";
  BuildOptions options;
  options.only = {recipe->name};
  options.standinsAllowed = recipe->conversion == "delta-standin";
  options.log = stderr;
  if (buildDatasets(manifestPath.string(), dataDir.string(), options) != 0)
    throw InputError("--mesh " + a.mesh + ": the dataset could not be built (the reason is above)");
  std::ifstream indexFile(dataDir / "index.json");
  const nlohmann::json index = nlohmann::json::parse(indexFile, nullptr, false);
  if (!index.is_object() || !index.contains(recipe->name))
    throw InputError("--mesh " + a.mesh + ": " + (dataDir / "index.json").string() + " does not list it after the build");
  a.mesh = relativeToCurrentDirectory((dataDir / index[recipe->name].at("file").get<std::string>()).string());

  const nlohmann::json& e = recipe->entry;
  if (a.tf.empty() && e.contains("tf") && e["tf"].is_string())
    a.tf = relativeToCurrentDirectory((manifestDir / e["tf"].get<std::string>()).string());
  if (a.dir.empty() && a.up.empty() && e.contains("view")) {
    const nlohmann::json& v = e["view"];
    if (v.contains("dir")) a.dir = vecText(v["dir"]);
    if (v.contains("up")) a.up = vecText(v["up"]);
  }
}

}  // namespace umvr
