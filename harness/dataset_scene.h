// `--mesh NAME` for a dataset of datasets/manifest.json (blunt, post, spx, ...): the built
// file, built on demand from the raw files, with the dataset's transfer function and view as
// defaults.
#pragma once
#include <string>

#include "scene.h"

namespace umvr {

// When args.mesh is a dataset name of `manifestPath` (and no file of that name exists), point
// it at <manifest dir>/data/<name>.vtk, building that first when it is missing or stale, and
// take the dataset's transfer function and view direction/up where the user gave none.
// Throws InputError when the raw files are missing (saying how to get them) or the name is
// neither a file nor a dataset. `manifestPath` empty: <source dir>/datasets/manifest.json.
void resolveDatasetName(SceneArgs& args, const std::string& manifestPath = "");

// `path` relative to the current directory when it lies under it, else unchanged: a resolved
// dataset is recorded in results (which are committed) as the user would type it.
std::string relativeToCurrentDirectory(const std::string& path);

}  // namespace umvr
