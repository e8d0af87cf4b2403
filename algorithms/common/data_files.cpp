#include "data_files.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "error.h"
#include "sha256.h"

#ifndef UMVR_SOURCE_DIR_DEFAULT
#define UMVR_SOURCE_DIR_DEFAULT "."
#endif

namespace umvr {

std::string sourceDir() {
  const char* env = std::getenv("UMVR_SOURCE_DIR");
  return env && *env ? env : UMVR_SOURCE_DIR_DEFAULT;
}

std::string defaultRawDataDir() {
  return (std::filesystem::path(sourceDir()) / ".." / "shared" / "datasets" / "raw").lexically_normal().string();
}

std::string downloadCacheDir() {
  return (std::filesystem::path(sourceDir()) / "datasets" / "downloads").lexically_normal().string();
}

std::optional<std::string> findRawFile(const std::string& relativePath, const std::string& sha256) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("UMVR_DATA_DIR"); env && *env) dirs.emplace_back(env);
  dirs.push_back(defaultRawDataDir());
  dirs.push_back(downloadCacheDir());
  std::string mismatch;
  for (const std::string& dir : dirs) {
    const std::filesystem::path p = std::filesystem::path(dir) / relativePath;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    const std::string digest = sha256File(p.string());
    if (digest == sha256) return p.string();
    if (mismatch.empty()) mismatch = p.string() + " has sha256 " + digest + ", expected " + sha256;
  }
  if (!mismatch.empty()) throw InputError(mismatch);
  return std::nullopt;
}

}  // namespace umvr
