// umvr-data fetch against file:// sources (the test machines have no network): download,
// resume, checksum refusal and the by-hand message when a source cannot be reached.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "../algorithms/common/sha256.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status;
  std::string output;
};

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Fetch : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("umvr_fetch_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "src" / "datasets");
    fs::create_directories(root_ / "remote");
  }
  void TearDown() override { fs::remove_all(root_); }

  // A manifest with one dataset whose one source is `url` with checksum `sha`.
  std::string manifest(const std::string& url, const std::string& sha) {
    const fs::path p = root_ / "manifest.json";
    std::ofstream(p) << R"({"datasets": [{"name": "toy", "sources": [{"path": "toy/a.bin", "sha256": ")" << sha
                     << R"(", "bytes": 8, "url": ")" << url
                     << R"("}], "conversion": {"kind": "plot3d"}, "standin": {"dims": [2, 2, 2]}}]})";
    return p.string();
  }

  // Run the tool with the lookup folders pointed into the test's own tree.
  ToolRun fetch(const std::string& manifestPath) {
    const std::string cmd = "env -u UMVR_DATA_DIR UMVR_SOURCE_DIR='" + (root_ / "src").string() + "' '" +
                            UMVR_DATA_TOOL + "' fetch --manifest '" + manifestPath + "' 2>&1";
    ToolRun r{0, ""};
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    r.status = pclose(p);
    return r;
  }

  fs::path cached() const { return root_ / "src" / "datasets" / "downloads" / "toy" / "a.bin"; }
  fs::path remote() const { return root_ / "remote" / "a.bin"; }
  std::string url() const { return "file://" + remote().string(); }

  fs::path root_;
};

TEST_F(Fetch, DownloadsVerifiesAndThenFindsItPresent) {
  std::ofstream(remote(), std::ios::binary) << "XXXXBBBB";
  const std::string m = manifest(url(), sha256Hex("XXXXBBBB"));
  ToolRun r = fetch(m);
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_EQ(bytesOf(cached()), "XXXXBBBB");
  EXPECT_NE(r.output.find("100% of 8 bytes"), std::string::npos) << r.output;
  r = fetch(m);
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_NE(r.output.find("present"), std::string::npos) << r.output;
}

TEST_F(Fetch, ResumesAPartialDownload) {
  // The partial file holds bytes the source does not: only a resumed download (which keeps
  // them and appends the rest) gives the checksum the manifest names.
  std::ofstream(remote(), std::ios::binary) << "XXXXBBBB";
  fs::create_directories(cached().parent_path());
  std::ofstream(cached().string() + ".part", std::ios::binary) << "AAAA";
  const ToolRun r = fetch(manifest(url(), sha256Hex("AAAABBBB")));
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_NE(r.output.find("resuming at byte 4"), std::string::npos) << r.output;
  EXPECT_EQ(bytesOf(cached()), "AAAABBBB");
  EXPECT_FALSE(fs::exists(cached().string() + ".part"));
}

TEST_F(Fetch, RefusesAWrongChecksumAndKeepsNothing) {
  std::ofstream(remote(), std::ios::binary) << "XXXXBBBB";
  const ToolRun r = fetch(manifest(url(), sha256Hex("something else")));
  EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.output;
  EXPECT_NE(r.output.find("expected " + sha256Hex("something else")), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(cached()));
  EXPECT_FALSE(fs::exists(cached().string() + ".part"));
}

TEST_F(Fetch, SaysWhatToDownloadByHandWhenOffline) {
  const std::string sha = sha256Hex("XXXXBBBB");
  const ToolRun r = fetch(manifest(url(), sha));  // the remote file does not exist
  EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.output;
  EXPECT_NE(r.output.find("download it by hand from " + url()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("save it as " + cached().lexically_normal().string() + " (sha256 " + sha), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(cached()));
}

}  // namespace
}  // namespace umvr
