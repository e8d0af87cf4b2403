// The parameters of one measured run (`umvr run`), shared by the child (which parses them)
// and the parent `umvr matrix` (which builds them per cell and turns them back into an argv),
// so that both sides agree on every option by construction.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "scene.h"

namespace umvr {

struct RunArgs {
  SceneArgs scene;
  std::string algorithm;
  std::string dataset;  // label only: the matrix's dataset name
  std::vector<std::string> options;
  int threads = 1;
  int repeat = 3;
  std::string counters = "perf";  // perf | cachegrind | none | valgrind-inside (internal)
  std::string out;                // result JSON
  std::string image;              // optional: save the image of the last frame
  bool loadOnly = false;          // load the mesh and exit: the RSS baseline
  bool statistics = false;        // one more frame, untimed, with the renderer's statistics on
  // Hidden test hooks (never used by the matrix configs of the paper).
  std::uint64_t selftestAllocateBytes = 0;
  bool selftestAllocate = false;
  bool selftestCrash = false;
  double selftestSleepSeconds = 0;
};

void addRunOptions(CLI::App& app, RunArgs& args);
// The argv (after "umvr") that reproduces `args` through addRunOptions.
std::vector<std::string> toArgv(const RunArgs& args);
// Every parameter, for the result file.
nlohmann::json parametersJson(const RunArgs& args);

}  // namespace umvr
