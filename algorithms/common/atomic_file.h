// Files that appear whole or not at all: the bytes go to a temporary beside the target, every
// write, the fsync and the close are checked, and only then is the temporary renamed over the
// target. A full disk, a file-size limit or a directory in the way leaves neither a partial
// file nor the temporary, and the error names the path and the system's reason.
#pragma once
#include <string>
#include <string_view>

namespace umvr {

// ".tmp-<pid>-<name>" in the target's folder (the extension stays last, for OpenImageIO).
std::string temporaryPathFor(const std::string& path);

// Before any work: refuse an output path that names a directory or lies in a missing folder,
// with an InputError naming `option` (e.g. "--out").
void checkOutputPath(const std::string& path, const std::string& option);

// Write `bytes` to `path` atomically; throws InputError "<path>: cannot write <what>: <reason>".
void writeFileAtomic(const std::string& path, std::string_view bytes, const std::string& what = "file");

// Make an already written temporary durable (fsync) and rename it to `path`; on failure the
// temporary is removed and InputError thrown as above.
void commitTemporary(const std::string& tmp, const std::string& path, const std::string& what = "file");

}  // namespace umvr
