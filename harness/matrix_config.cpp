#include "matrix_config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <fstream>

#include "../algorithms/common/error.h"
#include "../algorithms/common/integrator.h"
#include "../algorithms/common/registry.h"
#include "peer_dispatch.h"

namespace umvr {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string vec3Text(const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array() || v.size() != 3) throw InputError(where + ": expected [X, Y, Z] or \"X,Y,Z\"");
  std::string s;
  for (const auto& x : v) {
    if (!x.is_number()) throw InputError(where + ": expected numbers");
    std::ostringstream o;
    o.precision(17);
    o << x.get<double>();
    s += (s.empty() ? "" : ",") + o.str();
  }
  return s;
}

// A name that becomes a folder or file under the results folder: never a path of its own.
void checkFolderName(const std::string& name, const std::string& where) {
  bool ok = !name.empty() && name != "." && name != ".." && name[0] != '.' && name.size() <= 128;
  for (unsigned char c : name) ok &= c > 32 && c < 127 && c != '/' && c != '\\' && c != ':';
  if (!ok)
    throw InputError(where + ": '" + name + "' is not a folder name (printable, no '/', '\\' or ':', not starting with '.')");
}

std::int64_t integerIn(const json& o, const char* key, std::int64_t lo, std::int64_t hi, std::int64_t fallback,
                       const std::string& where) {
  if (!o.contains(key)) return fallback;
  const json& v = o[key];
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(hi)) ||
      v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
    throw InputError(where + ": '" + key + "' must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                     ", got " + v.dump());
  return v.get<std::int64_t>();
}

std::vector<std::string> algorithmNames(const json& v, const std::string& where) {
  if (!v.is_array()) throw InputError(where + ": must be an array of algorithm names (\"all\" for every one)");
  std::vector<std::string> out;
  for (const auto& a : v) {
    if (!a.is_string()) throw InputError(where + ": an algorithm is a name, got " + a.dump());
    const std::string key = a.get<std::string>();
    if (key == "all") {
      for (const auto& e : algorithms()) out.emplace_back(e.key);
    } else if (!findAlgorithm(key)) {
      throw InputError(where + ": unknown algorithm '" + key + "' (registered: " + algorithmList() + ")");
    } else {
      out.push_back(key);
    }
  }
  return out;
}

std::string str(const json& o, const char* key, const std::string& where) {
  if (!o.contains(key)) return "";
  if (!o[key].is_string()) throw InputError(where + ": '" + key + "' must be a string");
  return o[key].get<std::string>();
}

// Fill the scene from a config/manifest object: mesh, q, scalar, split, view, tf.
void applyScene(const json& o, SceneArgs& s, const std::string& where, const fs::path& base) {
  auto path = [&](const std::string& p) {
    if (p.empty() || p.rfind("builtin:", 0) == 0 || fs::path(p).is_absolute()) return p;
    return (base / p).lexically_normal().string();
  };
  for (const char* k : {"mesh", "file", "output", "path"})
    if (o.contains(k) && o[k].is_string() && s.mesh.empty()) s.mesh = path(o[k].get<std::string>());
  if (o.contains("q")) s.qFile = path(str(o, "q", where));
  if (o.contains("scalar")) s.scalar = str(o, "scalar", where);
  if (o.contains("split")) s.split = str(o, "split", where);
  if (o.contains("tf")) {
    // A preset name stays a name; anything that looks like a file is a path.
    const std::string t = str(o, "tf", where);
    s.tf = t.find('/') == std::string::npos && t.find('.') == std::string::npos ? t : path(t);
  }
  if (o.contains("tfRange")) {
    const json& r = o["tfRange"];
    if (r.is_array() && r.size() == 2) s.tfRange = std::to_string(r[0].get<double>()) + "," + std::to_string(r[1].get<double>());
    else s.tfRange = str(o, "tfRange", where);
  }
  if (o.contains("view")) {
    const json& v = o["view"];
    if (!v.is_object()) throw InputError(where + ": 'view' must be an object");
    if (v.contains("dir")) s.dir = vec3Text(v["dir"], where + ".view.dir");
    if (v.contains("up")) s.up = vec3Text(v["up"], where + ".view.up");
    if (v.contains("center")) s.center = vec3Text(v["center"], where + ".view.center");
    if (v.contains("width")) {
      if (!v["width"].is_number() || !(v["width"].get<double>() > 0) || !std::isfinite(v["width"].get<double>()))
        throw InputError(where + ".view.width: must be a positive number, got " + v["width"].dump());
      s.width = v["width"].get<double>();
    }
  }
}

// Look a dataset name up in datasets/manifest.json (an array or object under "datasets", or
// the top-level object); the generated file must exist.
DatasetSpec resolveNamed(const std::string& name, const std::string& manifestPath) {
  DatasetSpec d;
  d.name = name;
  const std::string how = "not built: run `make datasets` (expected in datasets/data/)";
  if (name.rfind("builtin:", 0) == 0) {
    d.scene.mesh = name;
    d.name = name.substr(8);
    return d;
  }
  if (!manifestPath.empty() && fs::exists(manifestPath)) {
    std::ifstream f(manifestPath);
    json m;
    try {
      m = json::parse(f);
    } catch (const json::exception& e) {
      throw InputError(manifestPath + ": not valid JSON: " + e.what());
    }
    const json& list = m.contains("datasets") ? m["datasets"] : m;
    json entry;
    if (list.is_array()) {
      for (const auto& e : list)
        if (e.is_object() && e.value("name", "") == name) entry = e;
    } else if (list.is_object() && list.contains(name)) {
      entry = list[name];
    }
    if (entry.is_object()) {
      // The manifest describes how a dataset is built; the run reads the built file
      // (datasets/data/<name>.vtk) with the manifest's default view and transfer function,
      // whose paths are relative to the manifest's folder.
      const fs::path manifestDir = fs::path(manifestPath).parent_path();
      json scene = json::object();
      if (entry.contains("view")) scene["view"] = entry["view"];
      if (entry.contains("tf") && entry["tf"].is_string()) scene["tf"] = entry["tf"];
      applyScene(scene, d.scene, manifestPath + ": " + name, manifestDir.empty() ? fs::path(".") : manifestDir);
      if (d.scene.tf.find('/') != std::string::npos && !fs::exists(d.scene.tf)) {
        // Same transfer function for every algorithm either way; say which one was used.
        d.note = "transfer function " + d.scene.tf + " not found; the 'default' preset was used";
        d.scene.tf = "default";
      }
      d.standIn = name.size() > 8 && name.substr(name.size() - 8) == "-standin";
      const fs::path dataDir = manifestDir / "data";
      std::string file = name + ".vtk";
      std::ifstream indexFile(dataDir / "index.json");
      if (indexFile) {
        try {
          const json index = json::parse(indexFile);
          if (index.contains(name) && index[name].contains("file")) file = index[name]["file"].get<std::string>();
        } catch (const json::exception&) {
        }
      }
      d.scene.mesh = (dataDir / file).lexically_normal().string();
      if (!fs::exists(d.scene.mesh)) d.missing = d.scene.mesh + " " + how;
      return d;
    }
  }
  for (const char* ext : {".vtk", ".off"}) {
    const fs::path p = fs::path("datasets") / "data" / (name + ext);
    if (fs::exists(p)) {
      d.scene.mesh = p.string();
      return d;
    }
  }
  // A name the manifest does not know is a mistake in the configuration, not a dataset to
  // build: say which names there are.
  std::string known;
  if (!manifestPath.empty() && fs::exists(manifestPath)) {
    std::ifstream f(manifestPath);
    const json m = json::parse(f, nullptr, false);
    const json& list = m.is_object() && m.contains("datasets") ? m["datasets"] : m;
    if (list.is_array())
      for (const auto& e : list)
        if (e.is_object() && e.contains("name") && e["name"].is_string())
          known += (known.empty() ? "" : ", ") + e["name"].get<std::string>();
    if (list.is_object())
      for (const auto& [k, v] : list.items()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("dataset '" + name + "': not in " + manifestPath + " (known: " + (known.empty() ? "none" : known) +
                     ") and no datasets/data/" + name + ".vtk or .off");
  }
  throw InputError("dataset '" + name + "': no manifest at " + (manifestPath.empty() ? "(none given)" : manifestPath) +
                   " and no datasets/data/" + name + ".vtk or .off (use builtin:NAME or an object with \"mesh\")");
}

std::vector<std::string> sizeList(const json& v, const std::string& where) {
  std::vector<std::string> out;
  if (!v.is_array()) throw InputError(where + ": expected an array of sizes");
  for (const auto& s : v) {
    if (s.is_number_integer()) {
      // Range first: get<int>() would wrap 4294967312 to 16.
      if (!s.is_number_unsigned() || s.get<std::uint64_t>() < 1 || s.get<std::uint64_t>() > 32768)
        throw InputError(where + ": size " + s.dump() + " is not in 1..32768");
      out.push_back(std::to_string(s.get<int>()) + "x" + std::to_string(s.get<int>()));
    }
    else if (s.is_string()) out.push_back(s.get<std::string>());
    else throw InputError(where + ": a size is 512 or \"640x480\"");
    int w, h;
    try {
      parseSize(out.back(), w, h);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  return out;
}

std::string optionsLabel(const std::vector<std::string>& options) {
  std::string s;
  for (std::string o : options) {
    for (char& c : o)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '-';
    s += "-" + o;
  }
  return s;
}

}  // namespace

std::string sizeLabel(const std::string& size) {
  const auto x = size.find('x');
  if (x != std::string::npos && size.substr(0, x) == size.substr(x + 1)) return size.substr(0, x);
  return size;
}

MatrixConfig loadMatrixConfig(const std::string& path, const std::string& manifestPath) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot read matrix configuration");
  json j;
  try {
    j = json::parse(f);
  } catch (const json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(path + ": expected a JSON object");
  static const std::vector<std::string> known = {"name", "description", "algorithms", "datasets", "sizes",
                                                 "cachegrindSizes", "cachegrindAlgorithms", "statisticsSizes", "options",
                                                 "integrator", "threads", "repeat", "repeatBySize",
                                                 "timeLimitSeconds", "skipOverTimeLimit", "memoryLimitBytes",
                                                 "pinFastestCpu", "selftest"};
  for (const auto& [k, v] : j.items())
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw InputError(path + ": unknown key '" + k + "'");
  MatrixConfig c;
  c.file = path;
  c.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "";
  checkFolderName(c.name, path + ": name");
  try {
    if (!j.contains("algorithms")) throw InputError(path + ": 'algorithms' is missing");
    c.algorithms = algorithmNames(j["algorithms"], path + ": algorithms");
    if (!j.contains("datasets") || !j["datasets"].is_array() || j["datasets"].empty())
      throw InputError(path + ": 'datasets' must be a non-empty array");
    for (const auto& d : j["datasets"]) {
      if (d.is_string()) {
        c.datasets.push_back(resolveNamed(d.get<std::string>(), manifestPath));
      } else if (d.is_object()) {
        DatasetSpec spec;
        const std::string where = path + ": dataset";
        for (const auto& [k, v] : d.items())
          if (k != "name" && k != "mesh" && k != "q" && k != "scalar" && k != "split" && k != "view" && k != "tf" &&
              k != "tfRange" && k != "note")
            throw InputError(where + " " + d.value("name", "") + ": unknown key '" + k + "'");
        // A named entry may refine a manifest dataset (e.g. another view).
        if (!d.contains("mesh") && d.contains("name") && d["name"].is_string())
          spec = resolveNamed(d["name"].get<std::string>(), manifestPath);
        spec.name = str(d, "name", where);
        applyScene(d, spec.scene, where + " '" + spec.name + "'", fs::path("."));
        if (spec.name.empty()) throw InputError(where + ": needs a 'name'");
        if (d.contains("mesh")) {
          spec.missing.clear();
          const std::string m = spec.scene.mesh;
          if (m.rfind("builtin:", 0) != 0 && !fs::exists(m))
            spec.missing = m + " not found (run `make datasets` to build generated datasets)";
        }
        c.datasets.push_back(spec);
      } else {
        throw InputError(path + ": a dataset is a name or an object");
      }
      checkFolderName(c.datasets.back().name, path + ": datasets: name");
    }
    for (std::size_t a = 0; a < c.datasets.size(); ++a)
      for (std::size_t b = a + 1; b < c.datasets.size(); ++b)
        if (c.datasets[a].name == c.datasets[b].name)
          throw InputError(path + ": datasets: '" + c.datasets[a].name + "' is named twice");
    c.sizes = sizeList(j.value("sizes", json::array()), path + ": sizes");
    if (c.sizes.empty()) throw InputError(path + ": 'sizes' must not be empty");
    if (j.contains("cachegrindSizes")) c.cachegrindSizes = sizeList(j["cachegrindSizes"], path + ": cachegrindSizes");
    if (j.contains("cachegrindAlgorithms"))
      c.cachegrindAlgorithms = algorithmNames(j["cachegrindAlgorithms"], path + ": cachegrindAlgorithms");
    if (j.contains("statisticsSizes")) c.statisticsSizes = sizeList(j["statisticsSizes"], path + ": statisticsSizes");
    for (const auto& size : c.statisticsSizes)
      if (std::find(c.sizes.begin(), c.sizes.end(), size) == c.sizes.end())
        throw InputError(path + ": statisticsSizes: " + size + " is not one of 'sizes'");
    c.optionSets = j.value("options", json::object());
    if (!c.optionSets.is_object()) throw InputError(path + ": 'options' must be an object {\"algorithm\": [[...], ...]}");
    for (const auto& [algo, sets] : c.optionSets.items()) {
      const std::string where = path + ": options." + algo;
      if (!findAlgorithm(algo)) throw InputError(where + ": unknown algorithm (registered: " + algorithmList() + ")");
      bool ok = sets.is_array();
      for (const auto& set : sets) {
        ok &= set.is_array();
        if (ok)
          for (const auto& o : set) ok &= o.is_string();
      }
      if (!ok) throw InputError(where + ": must be an array of option lists, e.g. [[], [\"precision=float\"]]");
    }
    if (j.contains("integrator")) {
      if (!j["integrator"].is_string()) throw InputError(path + ": 'integrator' must be a string");
      c.integrator = j["integrator"].get<std::string>();
      try {
        parseIntegrator(c.integrator);
      } catch (const InputError& e) {
        throw InputError(path + ": integrator: " + e.what());
      }
    }
    c.threads = int(integerIn(j, "threads", 1, 256, c.threads, path));
    c.repeat = int(integerIn(j, "repeat", 1, 1000, c.repeat, path));
    if (j.contains("repeatBySize")) {
      const json& r = j["repeatBySize"];
      if (!r.is_object()) throw InputError(path + ": 'repeatBySize' must be an object {\"4096\": 1, ...}");
      for (const auto& [size, n] : r.items()) {
        // A key is a size as in 'sizes': "4096" (square) or "640x480".
        const bool square = !size.empty() && size.size() < 6 && std::all_of(size.begin(), size.end(), ::isdigit);
        const std::vector<std::string> one =
            sizeList(json::array({square ? json(std::uint64_t(std::stoul(size))) : json(size)}), path + ": repeatBySize");
        const std::string where = path + ": repeatBySize." + size;
        if (std::find(c.sizes.begin(), c.sizes.end(), one[0]) == c.sizes.end())
          throw InputError(where + ": not one of 'sizes'");
        if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > 1000)
          throw InputError(where + ": must be a whole number in [1, 1000], got " + n.dump());
        c.repeatBySize[one[0]] = n.get<int>();
      }
    }
    if (j.contains("skipOverTimeLimit")) {
      if (!j["skipOverTimeLimit"].is_boolean()) throw InputError(path + ": 'skipOverTimeLimit' must be true or false");
      c.skipOverTimeLimit = j["skipOverTimeLimit"].get<bool>();
    }
    if (j.contains("pinFastestCpu")) {
      if (!j["pinFastestCpu"].is_boolean()) throw InputError(path + ": 'pinFastestCpu' must be true or false");
      c.pinFastestCpu = j["pinFastestCpu"].get<bool>();
    }
    if (j.contains("timeLimitSeconds")) {
      const json& t = j["timeLimitSeconds"];
      // A limit of 0 or less would turn the limit off: refuse it, every cell must end.
      if (!t.is_number() || !(t.get<double>() > 0) || !(t.get<double>() <= 1e6))
        throw InputError(path + ": 'timeLimitSeconds' must be a number in (0, 1e6], got " + t.dump());
      c.timeLimitSeconds = t.get<double>();
    }
    if (j.contains("memoryLimitBytes")) {
      const json& m = j["memoryLimitBytes"];
      if (!m.is_number_unsigned())
        throw InputError(path + ": 'memoryLimitBytes' must be a whole number of bytes >= 0 (0: no limit), got " + m.dump());
      c.memoryLimitBytes = m.get<std::uint64_t>();
    }
    c.selftest = j.value("selftest", json::object());
    if (!c.selftest.is_object()) throw InputError(path + ": 'selftest' must be an object");
    for (const auto& [k, v] : c.selftest.items()) {
      const bool ok = ((k == "crashAtSize" || k == "sleepAtSize") && v.is_string()) ||
                      (k == "sleepSeconds" && v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 3600);
      if (!ok) throw InputError(path + ": selftest." + k + ": unknown key or bad value " + v.dump());
    }
  } catch (const json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  return c;
}

std::string baselinePath(const MatrixConfig& c, const std::string& rawDir, const DatasetSpec& d) {
  return (fs::path(rawDir) / c.name / "_baseline" / (d.name + ".json")).string();
}

std::vector<MatrixCell> expandCells(const MatrixConfig& c, const std::string& rawDir) {
  std::vector<MatrixCell> cells;
  auto add = [&](std::size_t di, const std::string& algo, const std::string& size,
                 const std::vector<std::string>& options, bool cachegrind) {
    const DatasetSpec& d = c.datasets[di];
    MatrixCell cell;
    cell.dataset = di;
    cell.key = algo + "/" + d.name + "/" + sizeLabel(size) + optionsLabel(options) + (cachegrind ? "-cachegrind" : "");
    cell.resultPath = (fs::path(rawDir) / c.name / (cell.key + ".json")).string();
    RunArgs& r = cell.run;
    r.scene = d.scene;
    r.scene.size = size;
    r.scene.integrator = c.integrator;
    r.algorithm = algo;
    r.dataset = d.name;
    r.options = options;
    r.threads = c.threads;
    const auto bySize = c.repeatBySize.find(size);
    r.repeat = cachegrind ? 1 : bySize != c.repeatBySize.end() ? bySize->second : c.repeat;
    r.counters = cachegrind ? "cachegrind" : "perf";
    r.statistics = !cachegrind && std::find(c.statisticsSizes.begin(), c.statisticsSizes.end(), size) != c.statisticsSizes.end();
    if (c.selftest.is_object()) {
      if (c.selftest.value("crashAtSize", "") == size) r.selftestCrash = true;
      if (c.selftest.value("sleepAtSize", "") == size) r.selftestSleepSeconds = c.selftest.value("sleepSeconds", 60.0);
    }
    if (isPeerAlgorithm(algo)) cell.skipReason = peerUnavailableReason(algo);
    else if (!findAlgorithm(algo)) cell.skipReason = "algorithm '" + algo + "' is not built (registered: " + algorithmList() + ")";
    if (cell.skipReason.empty() && !d.missing.empty()) cell.skipReason = d.missing;
    cells.push_back(std::move(cell));
  };
  auto addCachegrind = [&](const std::string& size) {
    for (std::size_t di = 0; di < c.datasets.size(); ++di)
      for (const auto& algo : c.cachegrindAlgorithms.empty() ? c.algorithms : c.cachegrindAlgorithms)
        add(di, algo, size, {}, true);
  };
  for (const auto& size : c.sizes)
    for (std::size_t di = 0; di < c.datasets.size(); ++di)
      for (const auto& algo : c.algorithms) {
        std::vector<std::vector<std::string>> sets = {{}};
        if (c.optionSets.contains(algo)) sets = c.optionSets[algo].get<std::vector<std::vector<std::string>>>();
        for (const auto& o : sets) add(di, algo, size, o, false);
      }
  // Last: their instruction and miss counts do not change with the machine's load, so they
  // can run when it is shared, and they take hours under valgrind.
  for (const auto& size : c.cachegrindSizes) addCachegrind(size);
  return cells;
}

}  // namespace umvr
