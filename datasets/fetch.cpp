#include "fetch.h"

#include <curl/curl.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "../algorithms/common/data_files.h"
#include "../algorithms/common/error.h"
#include "../algorithms/common/sha256.h"
#include "manifest.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

struct Transfer {
  std::FILE* out = nullptr;
  std::string label;
  curl_off_t resumedBytes = 0;
  curl_off_t expectedBytes = 0;
  int lastPercent = -1;
};

std::size_t writeChunk(char* data, std::size_t size, std::size_t count, void* user) {
  return std::fwrite(data, size, count, static_cast<Transfer*>(user)->out);
}

// One line per 10% so that logs stay short; a terminal sees it rewritten in place.
int showProgress(void* user, curl_off_t total, curl_off_t now, curl_off_t, curl_off_t) {
  Transfer& t = *static_cast<Transfer*>(user);
  const curl_off_t whole = total > 0 ? total + t.resumedBytes : t.expectedBytes;
  if (whole <= 0) return 0;
  const int percent = int(100 * (now + t.resumedBytes) / whole);
  if (percent / 10 != t.lastPercent / 10) {
    std::fprintf(stderr, "umvr-data: fetch %s: %3d%% of %lld bytes\n", t.label.c_str(), percent, (long long)whole);
    t.lastPercent = percent;
  }
  return 0;
}

// Download `url` onto the end of `part`; returns an error text, empty on success.
std::string download(const std::string& url, const fs::path& part, const SourceFile& f, long connectTimeout) {
  Transfer t;
  t.label = f.path;
  t.expectedBytes = curl_off_t(f.bytes);
  std::error_code ec;
  t.resumedBytes = fs::exists(part, ec) ? curl_off_t(fs::file_size(part, ec)) : 0;
  if (t.expectedBytes > 0 && t.resumedBytes >= t.expectedBytes) t.resumedBytes = 0;  // a full but bad file
  t.out = std::fopen(part.c_str(), t.resumedBytes > 0 ? "ab" : "wb");
  if (!t.out) return "cannot write " + part.string();
  if (t.resumedBytes > 0)
    std::fprintf(stderr, "umvr-data: fetch %s: resuming at byte %lld\n", f.path.c_str(), (long long)t.resumedBytes);
  CURL* curl = curl_easy_init();
  char error[CURL_ERROR_SIZE] = "";
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(curl, CURLOPT_FAILONERROR, 1L);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT, connectTimeout);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error);
  curl_easy_setopt(curl, CURLOPT_RESUME_FROM_LARGE, t.resumedBytes);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, writeChunk);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &t);
  curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, showProgress);
  curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &t);
  const CURLcode rc = curl_easy_perform(curl);
  curl_easy_cleanup(curl);
  const bool closed = std::fclose(t.out) == 0;
  if (rc != CURLE_OK) return std::string(*error ? error : curl_easy_strerror(rc));
  if (!closed) return "cannot write " + part.string();
  return "";
}

}  // namespace

int fetchRawFiles(const std::string& manifestPath, const FetchOptions& o) {
  const std::vector<DatasetRecipe> specs = loadManifest(manifestPath);
  const fs::path cache = downloadCacheDir();
  curl_global_init(CURL_GLOBAL_DEFAULT);
  int missing = 0;
  for (const DatasetRecipe& s : specs) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), s.name) == o.only.end()) continue;
    for (const SourceFile& f : s.sources) {
      const fs::path target = cache / f.path, part = fs::path(target.string() + ".part");
      std::string problem;
      try {
        if (const std::optional<std::string> p = findRawFile(f.path, f.sha256)) {
          std::printf("umvr-data: fetch %s: present (%s)\n", f.path.c_str(), p->c_str());
          continue;
        }
      } catch (const InputError& e) {
        problem = e.what();  // a bad copy in a lookup folder: download a good one beside it
      }
      if (f.url.empty()) {
        problem = "no public URL in the manifest";
      } else {
        fs::create_directories(target.parent_path());
        problem = download(f.url, part, f, o.connectTimeoutSeconds);
        if (problem.empty()) {
          const std::string digest = sha256File(part.string());
          if (digest == f.sha256) {
            fs::rename(part, target);
            std::printf("umvr-data: fetch %s: downloaded and verified (%s)\n", f.path.c_str(), target.c_str());
            continue;
          }
          fs::remove(part);  // a wrong file cannot be resumed into a right one
          problem = "the download has sha256 " + digest + ", expected " + f.sha256;
        }
      }
      ++missing;
      std::fprintf(stderr,
                   "umvr-data: fetch %s (%s): FAILED: %s\n"
                   "  download it by hand from %s\n"
                   "  and save it as %s (sha256 %s%s), or put it under $UMVR_DATA_DIR/%s\n",
                   f.path.c_str(), s.name.c_str(), problem.c_str(), f.url.empty() ? "its source" : f.url.c_str(),
                   target.c_str(), f.sha256.c_str(),
                   f.bytes ? (", " + std::to_string(f.bytes) + " bytes").c_str() : "", f.path.c_str());
    }
  }
  curl_global_cleanup();
  return missing;
}

}  // namespace umvr
