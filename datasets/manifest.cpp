#include "manifest.h"

#include <fstream>

#include "../algorithms/common/error.h"
#include "../algorithms/common/mesh_io.h"
#include "standin.h"
#include "subdivide.h"

namespace umvr {
namespace {

Vec3 vec3(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw InputError("manifest: " + what + " must be [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

std::vector<DatasetRecipe> loadManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw inputError(path, 0, "cannot open the manifest");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw inputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  std::vector<DatasetRecipe> out;
  try {
    for (const auto& e : root.at("datasets")) {
      DatasetRecipe s;
      s.entry = e;
      s.name = e.at("name").get<std::string>();
      for (const auto& f : e.value("sources", nlohmann::json::array()))
        s.sources.push_back({f.at("path").get<std::string>(), f.at("sha256").get<std::string>(),
                             f.value("url", std::string()), f.value("bytes", std::uint64_t(0))});
      const auto& c = e.at("conversion");
      s.conversion = c.at("kind").get<std::string>();
      s.split = c.value("split", std::string("tet5"));
      s.scalar = c.value("scalar", std::string());
      s.levels = c.value("levels", 0);
      const auto& st = e.at("standin");
      for (int k = 0; k < 3; ++k) s.dims[k] = st.at("dims").at(k).get<int>();
      if (st.contains("lo")) s.standinLo = vec3(st["lo"], s.name + ".standin.lo");
      if (st.contains("hi")) s.standinHi = vec3(st["hi"], s.name + ".standin.hi");
      if (s.conversion != "plot3d" && s.conversion != "off-red" && s.conversion != "delta-standin")
        throw InputError("manifest: " + s.name + ": unknown conversion '" + s.conversion + "'");
      if (s.split != "tet5" && s.split != "hex") throw InputError("manifest: " + s.name + ": split must be tet5 or hex");
      out.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw inputError(path, 0, std::string("bad manifest entry: ") + e.what());
  }
  return out;
}

BuiltDataset buildDataset(const DatasetRecipe& s, const std::vector<std::string>& paths) {
  bool haveAll = s.conversion != "delta-standin" && paths.size() == s.sources.size();
  for (const auto& p : paths) haveAll &= !p.empty();
  BuiltDataset b;
  b.standin = !haveAll;
  b.fileStem = b.standin && s.conversion != "delta-standin" ? s.name + "-standin" : s.name;
  const bool hex = s.split == "hex";
  const auto [ni, nj, nk] = s.dims;
  if (s.conversion == "delta-standin") {
    b.mesh = makeDeltaStandin(ni, nj, nk, hex);
    b.scalarName = "density_like";
  } else if (s.conversion == "plot3d") {
    if (haveAll) {
      b.mesh = loadPlot3d(paths.at(0), paths.at(1), s.scalar, hex ? PlotSplit::Hex : PlotSplit::Tet5);
      b.scalarName = s.scalar;
    } else {
      b.mesh = makeGridStandin(ni, nj, nk, s.standinLo, s.standinHi, hex);
      b.scalarName = "standin_scalar";
    }
  } else {  // off-red
    Mesh base = haveAll ? loadOff(paths.at(0)) : makeGridStandin(ni, nj, nk, s.standinLo, s.standinHi, false);
    b.mesh = subdivideRed(base, s.levels);
    b.scalarName = haveAll ? s.scalar : "standin_scalar";
  }
  b.mesh.label = b.fileStem;
  return b;
}

}  // namespace umvr
