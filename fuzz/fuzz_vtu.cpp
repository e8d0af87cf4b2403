// libFuzzer target: VTK XML unstructured grids (.vtu, every encoding), through loadVtu: the
// sniffing, VTK's reader in its module, then the suite's cell and scalar checks. VTK reads
// files only, so each input is written to one scratch file first. Only InputError may escape.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "../algorithms/common/error.h"
#include "../algorithms/common/mesh_io.h"
#include "fuzz_input.h"

namespace {

const std::string& scratchPath() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp") + "/umvr-fuzz-vtu-" + std::to_string(::getpid()) + ".vtu";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratchPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  const bool written = std::fwrite(data, 1, size, f) == size;
  if (std::fclose(f) != 0 || !written) std::abort();
  try {
    // Odd sizes ask for a named array, so the by-name path is fuzzed too.
    umvr::loadVtu(path, size % 2 ? "s" : "");
  } catch (const umvr::InputError&) {
  }
  return 0;
}
