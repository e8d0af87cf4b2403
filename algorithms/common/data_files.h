// Raw input files the project does not generate (ARCHITECTURE.md §6): looked up in
// $UMVR_DATA_DIR, then in <source dir>/../shared/datasets/raw, then in the download cache
// <source dir>/datasets/downloads (`umvr-data fetch`), and accepted only when their sha256
// matches.
#pragma once
#include <optional>
#include <string>

namespace umvr {

// $UMVR_SOURCE_DIR when set (ctest sets it), otherwise the directory this build was
// configured from.
std::string sourceDir();

// <source dir>/../shared/datasets/raw.
std::string defaultRawDataDir();

// <source dir>/datasets/downloads: where `umvr-data fetch` puts what it downloads (git-ignored).
std::string downloadCacheDir();

// Path of `relativePath` (e.g. "blunt/bluntfinxyz.bin") in the first directory that has it
// with the given sha256 (lower-case hex); nullopt when no directory has the file. A file that
// is present but has another checksum is an InputError (a corrupt or different download must
// not be measured silently), unless a later directory holds a good copy.
std::optional<std::string> findRawFile(const std::string& relativePath, const std::string& sha256);

}  // namespace umvr
