// `umvr-data fetch` (make datasets): download each raw file of the manifest that no lookup
// folder holds (data_files.h) from its public URL into the download cache, resuming a partial
// download, showing progress and accepting the file only with the manifest's sha256.
#pragma once
#include <string>
#include <vector>

namespace umvr {

struct FetchOptions {
  std::vector<std::string> only;  // dataset names; empty: all
  long connectTimeoutSeconds = 20;
};

// Returns the number of files still missing; for each it has printed what to download by hand
// and where to put it.
int fetchRawFiles(const std::string& manifestPath, const FetchOptions& options);

}  // namespace umvr
