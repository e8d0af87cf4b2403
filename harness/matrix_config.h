// A matrix configuration (harness/paper.json, harness/quick.json): algorithms x datasets x
// sizes x option sets, with the limits each child runs under, expanded into cells.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "run_args.h"

namespace umvr {

struct DatasetSpec {
  std::string name;
  SceneArgs scene;           // mesh, scalar, view and transfer function; size set per cell
  std::string missing;       // non-empty: not available, and why (with how to build it)
  bool standIn = false;      // a generated stand-in for a dataset we do not have
  std::string note;          // e.g. the manifest's transfer function file is missing
};

struct MatrixCell {
  std::string key;           // "vfray/blunt/512-precision-float": what --only matches
  std::string resultPath;    // results/raw/<config>/<key>.json
  std::string skipReason;    // non-empty: recorded as skipped, not run
  std::size_t dataset = 0;   // index into MatrixConfig::datasets
  RunArgs run;               // the child's arguments (out filled by the matrix)
};

struct MatrixConfig {
  std::string name;
  std::string file;
  std::vector<std::string> algorithms;
  std::vector<DatasetSpec> datasets;
  std::vector<std::string> sizes;             // "WxH"
  std::vector<std::string> cachegrindSizes;   // extra cells run with --counters cachegrind
  std::vector<std::string> cachegrindAlgorithms;  // empty = all of `algorithms`
  // Sizes whose (plain) cells also render a statistics frame (`umvr run --statistics`):
  // VF-Ray's face-creation histogram, untimed. One extra frame per cell of a renderer that has
  // statistics, so the biggest images leave it out.
  std::vector<std::string> statisticsSizes;
  nlohmann::json optionSets;                  // {"vfray": [[], ["precision=float"]]}
  std::string integrator = "psi1024";
  int threads = 1;
  int repeat = 3;
  std::map<std::string, int> repeatBySize;    // "WxH" -> repeats there (the big images: fewer)
  // Skip a cell that an earlier cell of its algorithm and dataset shows cannot end in time: a
  // smaller image timed out, or its time scaled to this one's pixels exceeds the limit.
  bool skipOverTimeLimit = false;
  // Run each one-thread cell on the CPU that a probe just before it found fastest
  // (cpu_choice.h: a virtual machine may serve its CPUs at different speeds).
  bool pinFastestCpu = true;
  double timeLimitSeconds = 600;
  std::uint64_t memoryLimitBytes = 0;
  nlohmann::json selftest;                    // test hooks: {"crashAtSize": "16x16", ...}
};

// Parse CONFIG.json; dataset names are resolved through `manifestPath` when it exists, else
// datasets/data/<name>.{vtk,off}. Throws InputError naming the file and key.
MatrixConfig loadMatrixConfig(const std::string& path, const std::string& manifestPath);

// Every cell, in run order (size, dataset, algorithm, options; the cachegrind cells last), so
// that an interrupted matrix has whole rows of the smaller images; paths under `rawDir`.
std::vector<MatrixCell> expandCells(const MatrixConfig& config, const std::string& rawDir);

// results/raw/<config>/_baseline/<dataset>.json
std::string baselinePath(const MatrixConfig& config, const std::string& rawDir, const DatasetSpec& dataset);

// "512" for 512x512, else "640x480".
std::string sizeLabel(const std::string& size);

}  // namespace umvr
