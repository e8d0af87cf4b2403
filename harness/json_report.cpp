#include "json_report.h"

#include <unistd.h>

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
    e.push_back({{"name", m.name}, {"lifetime", lifetimeName(m.lifetime)}, {"account", accountName(m.account)},
                 {"currentBytes", m.currentBytes}, {"peakBytes", m.peakBytes}});
  return {{"structures", e},
          {"peakTotalBytes", r.peakTotalBytes},
          {"persistentBytes", r.persistentBytes()},
          {"statisticsPeakBytes", r.statisticsPeakBytes}};
}

nlohmann::json toJson(const CountingResource& res) {
  nlohmann::json s = nlohmann::json::object();
  for (const auto* n : res.structures())
    s[n->name()] = {{"currentBytes", n->currentBytes()}, {"peakBytes", n->peakBytes()}, {"account", accountName(n->account())}};
  // currentBytes and peakBytes are the algorithm's; statistics-only structures are apart.
  return {{"currentBytes", res.currentBytes()},
          {"peakBytes", res.peakBytes()},
          {"statisticsCurrentBytes", res.statisticsCurrentBytes()},
          {"statisticsPeakBytes", res.statisticsPeakBytes()},
          {"structures", s}};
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
  // How busy the machine was when the run started (the matrix's previous cell counts about
  // 1): a timing taken well above the core count is noise, and a reader can see it.
  double load = -1;
  std::ifstream("/proc/loadavg") >> load;
  return {{"gitSha", kUmvrGitSha},     {"compiler", kUmvrCompiler}, {"flags", kUmvrFlags},
          {"buildType", kUmvrBuildType}, {"build", kUmvrBuildKind}, {"cpu", cpu},              {"host", host},
          {"hardwareThreads", sysconf(_SC_NPROCESSORS_ONLN)}, {"loadAverage1m", load}};
}

}  // namespace umvr
