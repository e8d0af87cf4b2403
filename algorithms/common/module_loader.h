// Optional heavy libraries (VTK) live in small shared modules beside the umvr binary and are
// dlopen()ed on first use, so that a run which does not need them does not load them.
#pragma once
#include <string>

namespace umvr {

// The address of `symbol` in module `name` (e.g. "umvr_vtu" for libumvr_vtu.so), looked
// for beside the running executable, then in the build folder it was built in. Throws
// InputError naming `purpose` when the module or symbol cannot be loaded.
void* moduleSymbol(const std::string& name, const char* symbol, const std::string& purpose);

}  // namespace umvr
