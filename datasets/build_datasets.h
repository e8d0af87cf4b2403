// Build the manifest's datasets into a data folder (datasets/data/<name>.vtk and index.json),
// skipping those already up to date: `umvr-data build` (make datasets) and `umvr render
// --mesh NAME` (on demand) share it.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace umvr {

struct BuildOptions {
  std::vector<std::string> only;  // empty: every dataset
  bool standinsAllowed = true;    // false: a missing raw file is a failure, not a stand-in
  std::FILE* log = stdout;        // progress lines; problems always go to stderr
};

// Returns the number of datasets that failed (a bad checksum, a loader error, a missing raw
// file when stand-ins are not allowed). Throws InputError for a bad manifest or --only name.
int buildDatasets(const std::string& manifestPath, const std::string& outDir, const BuildOptions& options);

}  // namespace umvr
