#include "peer_dispatch.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "../algorithms/common/error.h"
#include "child_process.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

struct PeerEntry {
  std::string_view name, executable;
};
constexpr PeerEntry kPeers[] = {{"vtk-bunyk", "umvr-vtk-peer"}, {"vtk-zsweep", "umvr-vtk-peer"}};

const PeerEntry* findPeer(std::string_view name) {
  for (const PeerEntry& p : kPeers)
    if (p.name == name) return &p;
  return nullptr;
}

std::string besideSelf(std::string_view executable) {
  return (fs::path(selfExecutable()).parent_path() / executable).string();
}

// The first executable `name` on PATH, or "".
std::string onPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

}  // namespace

bool isPeerAlgorithm(std::string_view name) { return findPeer(name) != nullptr; }

std::string peerList() {
  std::string out;
  for (const PeerEntry& p : kPeers) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

std::string peerUnavailableReason(std::string_view name) {
  const PeerEntry* p = findPeer(name);
  if (!p) return "'" + std::string(name) + "' is not a peer (" + peerList() + ")";
  if (access(besideSelf(p->executable).c_str(), X_OK) != 0)
    return "peer '" + std::string(name) + "' is not built (" + std::string(p->executable) +
           " beside umvr; it is built when CMake finds VTK 9.1: libvtk9-dev)";
  if (!haveDisplay() && onPath("xvfb-run").empty())
    return "peer '" + std::string(name) + "' needs an X display: DISPLAY is unset and xvfb-run is not on PATH (xvfb xauth)";
  return "";
}

std::vector<std::string> peerArgv(const RunArgs& args) {
  const PeerEntry* p = findPeer(args.algorithm);
  if (!p) throw InputError("--algorithm " + args.algorithm + ": not a peer (" + peerList() + ")");
  std::vector<std::string> argv;
  // xvfb-run -a takes the first free display from -n on, and two started at once take the
  // same one (one then fails: "bad X server connection"); start each search at its own number.
  if (!haveDisplay())
    argv = {onPath("xvfb-run"), "-a", "-n", std::to_string(100 + getpid() % 800), "-s", "-screen 0 640x480x24"};
  argv.push_back(besideSelf(p->executable));
  for (const std::string& a : toArgv(args)) argv.push_back(a);
  return argv;
}

void execPeer(const RunArgs& args) {
  const std::string why = peerUnavailableReason(args.algorithm);
  if (!why.empty()) throw InputError("--algorithm " + args.algorithm + ": " + why);
  const std::vector<std::string> argv = peerArgv(args);
  std::vector<char*> cargv;
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  execv(cargv[0], cargv.data());
  throw InputError("--algorithm " + args.algorithm + ": cannot run " + argv[0] + ": " + std::strerror(errno));
}

}  // namespace umvr
