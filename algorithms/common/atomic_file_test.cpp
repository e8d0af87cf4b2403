// Atomic writes: a file-size limit (the portable stand-in for a full disk: RLIMIT_FSIZE with
// SIGXFSZ ignored makes write() fail with EFBIG, as ENOSPC would) leaves neither the target
// nor the temporary, and the message carries the system's reason, not "Success".
#include "atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "error.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("umvr_atomic_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Run `body` in a child under a file-size limit; its exit status: 0 = body returned true.
int underFileSizeLimit(rlim_t bytes, const std::function<bool()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit rl{bytes, bytes};
    setrlimit(RLIMIT_FSIZE, &rl);
    bool ok = false;
    try {
      ok = body();
    } catch (...) {
    }
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, FullDiskLeavesNothingAndSaysWhy) {
  const fs::path dir = freshDir("full");
  const std::string target = (dir / "result.json").string();
  const int status = underFileSizeLimit(100, [&] {
    try {
      writeFileAtomic(target, std::string(1000, 'x'), "result");
    } catch (const InputError& e) {
      return std::string(e.what()).find("result.json: cannot write result: File too large") != std::string::npos;
    }
    return false;
  });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(entries(dir), 0u) << "a partial file or the temporary was left behind";
  fs::remove_all(dir);
}

TEST(AtomicFile, WritesWholeFilesAndRefusesDirectories) {
  const fs::path dir = freshDir("dir");
  const std::string target = (dir / "a.txt").string();
  writeFileAtomic(target, "hello\n");
  std::ifstream f(target);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "hello");
  fs::create_directories(dir / "sub");
  try {
    writeFileAtomic((dir / "sub").string(), "x", "image");
    ADD_FAILURE() << "wrote over a directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write image: Is a directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(checkOutputPath((dir / "sub").string(), "--out"), InputError);
  EXPECT_THROW(checkOutputPath((dir / "missing" / "x.png").string(), "--out"), InputError);
  EXPECT_NO_THROW(checkOutputPath(target, "--out"));
  EXPECT_EQ(entries(dir), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace umvr
