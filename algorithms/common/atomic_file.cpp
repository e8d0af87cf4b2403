#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "error.h"

namespace umvr {
namespace {

// The message is built from the errno saved at the failing call: the cleanup that follows
// may overwrite errno (an "error: Success" otherwise).
[[noreturn]] void fail(const std::string& tmp, const std::string& path, const std::string& what, int savedErrno) {
  if (!tmp.empty()) ::unlink(tmp.c_str());
  throw InputError(path + ": cannot write " + what + ": " + std::strerror(savedErrno));
}

void refuseDirectory(const std::string& path, const std::string& what) {
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail("", path, what, EISDIR);
}

// Make the temporary's bytes durable, then put it in place: a full disk shows at fsync or
// close on some file systems, not at write.
void syncCloseAndRename(int fd, const std::string& tmp, const std::string& path, const std::string& what) {
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    fail(tmp, path, what, e);
  }
  if (::close(fd) != 0) fail(tmp, path, what, errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(tmp, path, what, errno);
}

}  // namespace

void checkOutputPath(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(option + ": " + path + " is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError(option + ": " + path + ": the folder " + parent.string() + " does not exist");
}

std::string temporaryPathFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + target.filename().string())).string();
}

void writeFileAtomic(const std::string& path, std::string_view bytes, const std::string& what) {
  refuseDirectory(path, what);
  const std::string tmp = temporaryPathFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("", path, what, errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(tmp, path, what, e);
    }
    done += std::size_t(n);
  }
  syncCloseAndRename(fd, tmp, path, what);
}

void commitTemporary(const std::string& tmp, const std::string& path, const std::string& what) {
  refuseDirectory(path, what);
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(tmp, path, what, errno);
  syncCloseAndRename(fd, tmp, path, what);
}

}  // namespace umvr
