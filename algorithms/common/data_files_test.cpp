// SHA-256 against the FIPS 180-4 / NIST example vectors, and the raw-file lookup order.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "data_files.h"
#include "error.h"
#include "sha256.h"

namespace umvr {
namespace {

TEST(Sha256, NistVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a', fed in uneven pieces so the block buffering is exercised.
  Sha256 s;
  const std::string chunk(997, 'a');
  std::size_t left = 1000000;
  while (left) {
    const std::size_t n = std::min(left, chunk.size());
    s.update(chunk.data(), n);
    left -= n;
  }
  EXPECT_EQ(s.hexDigest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Set an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(DataFiles, LookupOrderAndChecksum) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / ("umvr_data_files_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "data" / "set");
  fs::create_directories(root / "src");
  fs::create_directories(root / "shared" / "datasets" / "raw" / "set");
  std::ofstream(root / "data" / "set" / "a.bin") << "abc";
  std::ofstream(root / "shared" / "datasets" / "raw" / "set" / "b.bin") << "";
  const std::string abc = sha256Hex("abc"), empty = sha256Hex("");
  {
    ScopedEnv data("UMVR_DATA_DIR", (root / "data").string());
    ScopedEnv source("UMVR_SOURCE_DIR", (root / "src").string());
    EXPECT_EQ(fs::path(defaultRawDataDir()), (root / "shared" / "datasets" / "raw").lexically_normal());
    EXPECT_EQ(findRawFile("set/a.bin", abc), (root / "data" / "set" / "a.bin").string());
    EXPECT_EQ(fs::path(*findRawFile("set/b.bin", empty)), (root / "shared" / "datasets" / "raw" / "set" / "b.bin"));
    EXPECT_FALSE(findRawFile("set/c.bin", abc).has_value());
    // The download cache comes last.
    fs::create_directories(root / "src" / "datasets" / "downloads" / "set");
    std::ofstream(root / "src" / "datasets" / "downloads" / "set" / "c.bin") << "abc";
    EXPECT_EQ(fs::path(downloadCacheDir()), (root / "src" / "datasets" / "downloads").lexically_normal());
    EXPECT_EQ(fs::path(*findRawFile("set/c.bin", abc)), (root / "src" / "datasets" / "downloads" / "set" / "c.bin"));
    try {
      findRawFile("set/a.bin", empty);
      ADD_FAILURE() << "a checksum mismatch must be an error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a.bin has sha256 " + abc), std::string::npos) << e.what();
    }
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace umvr
