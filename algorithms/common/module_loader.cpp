#include "module_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "error.h"

namespace umvr {

void* moduleSymbol(const std::string& name, const char* symbol, const std::string& purpose) {
  // dlopen is thread-safe, but keep the first error message stable when two threads race.
  static std::mutex lock;
  const std::lock_guard<std::mutex> guard(lock);
  const std::string file = "lib" + name + ".so";
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string why = "not found beside the executable or in " UMVR_MODULE_DIR_DEFAULT;
  for (const std::filesystem::path& dir : {ec ? std::filesystem::path() : exe.parent_path(),
                                            std::filesystem::path(UMVR_MODULE_DIR_DEFAULT)}) {
    if (dir.empty() || !std::filesystem::exists(dir / file)) continue;
    void* handle = dlopen((dir / file).c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why = dlerror();
      continue;
    }
    if (void* f = dlsym(handle, symbol)) return f;
    why = std::string("no symbol ") + symbol + " in " + (dir / file).string();
  }
  throw InputError(purpose + ": cannot load the module " + file + ": " + why);
}

}  // namespace umvr
