#include "cachegrind.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../algorithms/common/error.h"
#include "child_process.h"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define UMVR_HAVE_CALLGRIND_H 1
#else
#define UMVR_HAVE_CALLGRIND_H 0
#endif

namespace umvr {

void cacheSimulationStart() {
#if UMVR_HAVE_CALLGRIND_H
  CALLGRIND_START_INSTRUMENTATION;
#endif
}

void cacheSimulationStop() {
#if UMVR_HAVE_CALLGRIND_H
  CALLGRIND_STOP_INSTRUMENTATION;
#endif
}

bool cacheSimulationRenderOnly() { return UMVR_HAVE_CALLGRIND_H; }

namespace {

std::string findValgrind() {
  if (const char* env = std::getenv("UMVR_VALGRIND")) return env;
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(ss, dir, ':');) {
    const auto p = std::filesystem::path(dir) / "valgrind";
    if (std::filesystem::exists(p)) return p.string();
  }
  throw InputError("--counters cachegrind: valgrind not found on PATH (install the valgrind package)");
}

std::vector<std::uint64_t> numbers(const std::string& text) {
  std::vector<std::uint64_t> v;
  std::stringstream ss(text);
  for (std::string item; ss >> item;) v.push_back(std::strtoull(item.c_str(), nullptr, 10));
  return v;
}

}  // namespace

nlohmann::json parseCacheSimulatorOutput(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cache simulator output missing");
  std::vector<std::string> events;
  std::vector<std::uint64_t> totals;
  nlohmann::json desc = nlohmann::json::array();
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("events:", 0) == 0) {
      std::stringstream ss(line.substr(7));
      for (std::string e; ss >> e;) events.push_back(e);
    } else if (line.rfind("totals:", 0) == 0) {
      totals = numbers(line.substr(7));  // callgrind: the instrumented part only
    } else if (line.rfind("summary:", 0) == 0 && totals.empty()) {
      totals = numbers(line.substr(8));  // cachegrind
    } else if (line.rfind("desc:", 0) == 0) {
      desc.push_back(line.substr(6));
    }
  }
  if (events.empty() || totals.size() != events.size())
    throw InputError(path + ": no events/summary lines in the cache simulator output");
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t i = 0; i < events.size(); ++i) counts[events[i]] = totals[i];
  nlohmann::json j = {{"events", counts}, {"description", desc}};
  auto ratio = [&](const char* num, const char* den, const char* name) {
    if (counts.contains(num) && counts.contains(den) && counts[den].get<std::uint64_t>() > 0)
      j[name] = double(counts[num].get<std::uint64_t>()) / double(counts[den].get<std::uint64_t>());
  };
  ratio("D1mr", "Dr", "l1dReadMissRatio");
  ratio("DLmr", "Dr", "llReadMissRatio");
  ratio("D1mw", "Dw", "l1dWriteMissRatio");
  ratio("I1mr", "Ir", "l1iMissRatio");
  ratio("Bcm", "Bc", "branchMispredictRatio");  // conditional branches (--branch-sim)
  return j;
}

nlohmann::json runUnderCacheSimulator(const RunArgs& args, const std::string& scratchPrefix) {
  RunArgs inner = args;
  inner.counters = "valgrind-inside";
  inner.out = scratchPrefix + ".inner.json";
  inner.image.clear();
  const std::string simOut = scratchPrefix + ".sim.out", log = scratchPrefix + ".valgrind.log";
  // A fixed, documented hierarchy rather than the host's: this VM reports a 512 MB
  // direct-mapped L3, which would make every LL ratio meaningless.
  const std::vector<std::string> cacheModel = {"--I1=32768,8,64", "--D1=32768,8,64", "--LL=33554432,16,64"};
  // Mispredicted branches too: on an unstructured mesh they, not instructions, separate a
  // renderer's cost per step from a structured one's (VF-Ray 6.8 per step on SPX, 1.7 on the
  // Blunt Fin at 512², stop 20). valgrind's predictor is simpler than the CPU's: a proxy.
  const std::string branchModel = "--branch-sim=yes";
  std::vector<std::string> argv;
  const auto shim = std::filesystem::path(selfExecutable()).parent_path() / "libumvr_valgrind_shim.so";
  if (std::filesystem::exists(shim)) argv = {"/usr/bin/env", "LD_PRELOAD=" + shim.string()};
  argv.push_back(findValgrind());
  argv.insert(argv.end(), cacheModel.begin(), cacheModel.end());
  if (cacheSimulationRenderOnly())
    argv.insert(argv.end(), {"--tool=callgrind", "--cache-sim=yes", branchModel, "--instr-atstart=no",
                             "--callgrind-out-file=" + simOut});
  else
    argv.insert(argv.end(), {"--tool=cachegrind", "--cache-sim=yes", branchModel, "--cachegrind-out-file=" + simOut});
  argv.push_back(selfExecutable());
  for (const auto& a : toArgv(inner)) argv.push_back(a);
  const ChildResult r = runChild(argv, {}, log);
  auto cleanup = [&] {
    std::error_code ec;
    for (const auto& p : {inner.out, simOut, log}) std::filesystem::remove(p, ec);
  };
  if (!r.ok()) {
    const std::string reason = r.failureReason({});
    cleanup();
    throw InputError("--counters cachegrind: the run under valgrind failed: " + reason);
  }
  nlohmann::json result;
  try {
    std::ifstream f(inner.out);
    result = nlohmann::json::parse(f);
    nlohmann::json sim = parseCacheSimulatorOutput(simOut);
    sim["simulated"] = true;
    sim["tool"] = cacheSimulationRenderOnly()
                      ? "valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes (cachegrind's simulators)"
                      : "valgrind --tool=cachegrind --cache-sim=yes --branch-sim=yes";
    sim["scope"] = cacheSimulationRenderOnly() ? "render only (instrumentation switched on around each frame)"
                                               : "whole process (load, prepare and render)";
    sim["frames"] = args.repeat;
    sim["cacheModel"] = {{"I1", "32 KiB, 8-way, 64 B lines"}, {"D1", "32 KiB, 8-way, 64 B lines"},
                         {"LL", "32 MiB, 16-way, 64 B lines"}};
    sim["branchModel"] =
        "valgrind's: 16,384 two-bit counters indexed by address and recent history (conditional, Bc/Bcm), "
        "a 512-entry target buffer (indirect, Bi/Bim); simpler than the CPU's predictor";
    result["simulatedCache"] = sim;
  } catch (const nlohmann::json::exception& e) {
    cleanup();
    throw InputError(std::string("--counters cachegrind: unreadable inner result: ") + e.what());
  }
  cleanup();
  return result;
}

}  // namespace umvr
