// umvr-data: builds the paper's datasets (datasets/manifest.json) into datasets/data/ and
// writes the hard-case scenes (datasets/hardcases). `make datasets` and `make hardcases`
// call it; both are no-ops when their outputs are up to date.
//
//   umvr-data fetch [--manifest datasets/manifest.json] [--only NAME]...   (into datasets/downloads)
//   umvr-data build [--manifest datasets/manifest.json] [--out datasets/data] [--only NAME]...
//   umvr-data hardcases [--out datasets/data/hardcases] [--size 33] [--gen build/bin/umvr-gen]
//
// Raw files come from $UMVR_DATA_DIR, ../shared/datasets/raw or the download cache
// datasets/downloads (data_files.h), verified by sha256; `fetch` fills the cache from the
// manifest's URLs. A dataset with a missing source is built as a stand-in of the same size,
// written as <name>-standin.vtk and flagged in datasets/data/index.json.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

#include "../algorithms/common/error.h"
#include "build_datasets.h"
#include "fetch.h"
#include "hardcases/hardcases.h"

int main(int argc, char** argv) {
  CLI::App app{"umvr-data: build the datasets and the hard-case scenes"};
  app.require_subcommand(1);
  std::string manifest = "datasets/manifest.json", out = "datasets/data", hardOut = "datasets/data/hardcases", gen;
  std::vector<std::string> only;
  int size = 33;
  CLI::App* fetch = app.add_subcommand("fetch", "Download the raw files no lookup folder has (resumes; checks sha256)");
  fetch->add_option("--manifest", manifest, "Manifest")->capture_default_str();
  fetch->add_option("--only", only, "Fetch only these datasets' files");
  CLI::App* build = app.add_subcommand("build", "Build the manifest's datasets (skips those up to date)");
  build->add_option("--manifest", manifest, "Manifest")->capture_default_str();
  build->add_option("--out", out, "Output folder")->capture_default_str();
  build->add_option("--only", only, "Build only these datasets");
  CLI::App* hard = app.add_subcommand("hardcases", "Write the hard-case scenes");
  hard->add_option("--out", hardOut, "Output folder")->capture_default_str();
  hard->add_option("--size", size, "Image size (square; odd keeps the lattice views aligned)")
      ->capture_default_str()
      ->check(CLI::Range(3, 4096));
  hard->add_option("--gen", gen, "umvr-gen executable: also write the TetGen scenes");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*fetch) {
      umvr::FetchOptions options;
      options.only = only;
      const int missing = umvr::fetchRawFiles(manifest, options);
      if (missing) std::fprintf(stderr, "umvr-data: fetch: %d file(s) still missing (see above)\n", missing);
      return missing ? 1 : 0;
    }
    if (*build) {
      umvr::BuildOptions options;
      options.only = only;
      const int failures = umvr::buildDatasets(manifest, out, options);
      return failures ? 1 : 0;
    }
    const auto names = umvr::writeHardCases(hardOut, size, gen);
    std::printf("umvr-data: %zu hard-case scenes in %s\n", names.size(), hardOut.c_str());
    return 0;
  } catch (const umvr::InputError& e) {
    std::fprintf(stderr, "umvr-data: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "umvr-data: error: %s\n", e.what());
    return 2;
  }
}
