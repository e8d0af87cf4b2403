#include "json_report.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../algorithms/common/error.h"
#include "version.h"

namespace umvr {

nlohmann::json toJson(const FrameStats& s) {
  nlohmann::json j = {{"rays", s.rays},
                      {"cellSteps", s.cellSteps},
                      {"segments", s.segments},
                      {"facesCreated", s.facesCreated},
                      {"faceCreationHistogram", s.faceCreationHistogram},
                      {"degenerateEvents", s.degenerateEvents},
                      {"unresolvedPixels", s.unresolvedPixels},
                      {"nanPixels", s.nanPixels},
                      {"threads", s.threads}};
  j["extra"] = nlohmann::json::object();
  for (const auto& [k, v] : s.extra) j["extra"][k] = v;
  return j;
}

nlohmann::json toJson(const MemoryReport& r) {
  nlohmann::json e = nlohmann::json::array();
  for (const auto& m : r.entries)
    e.push_back({{"name", m.name}, {"lifetime", lifetimeName(m.lifetime)}, {"currentBytes", m.currentBytes},
                 {"peakBytes", m.peakBytes}});
  return {{"structures", e}, {"peakTotalBytes", r.peakTotalBytes}, {"persistentBytes", r.persistentBytes()}};
}

nlohmann::json toJson(const CountingResource& res) {
  nlohmann::json s = nlohmann::json::object();
  for (const auto* n : res.structures()) s[n->name()] = {{"currentBytes", n->currentBytes()}, {"peakBytes", n->peakBytes()}};
  return {{"currentBytes", res.currentBytes()}, {"peakBytes", res.peakBytes()}, {"structures", s}};
}

nlohmann::json toJson(const MeshInfo& i) {
  return {{"vertices", i.vertices},
          {"tets", i.tets},
          {"hexes", i.hexes},
          {"faces", i.faces},
          {"boundaryFaces", i.boundaryFaces},
          {"nonManifoldFaces", i.nonManifoldFaces},
          {"zeroVolumeCells", i.zeroVolumeCells},
          {"meshBytes", i.meshBytes},
          {"boundsMin", {i.bounds.lo.x, i.bounds.lo.y, i.bounds.lo.z}},
          {"boundsMax", {i.bounds.hi.x, i.bounds.hi.y, i.bounds.hi.z}},
          {"scalarMin", i.scalarMin},
          {"scalarMax", i.scalarMax}};
}

const char* gitSha() { return kUmvrGitSha; }

nlohmann::json buildContext() {
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return {{"gitSha", kUmvrGitSha},     {"compiler", kUmvrCompiler}, {"flags", kUmvrFlags},
          {"buildType", kUmvrBuildType}, {"cpu", cpu},              {"host", host},
          {"hardwareThreads", sysconf(_SC_NPROCESSORS_ONLN)}};
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp = target.parent_path() / (".tmp-" + std::to_string(getpid()) + "-" + target.filename().string());
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw InputError(path + ": cannot write file");
    f << text;
    if (!f.flush()) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(path + ": cannot write file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write file: " + ec.message());
  }
}

}  // namespace umvr
