// The boundary between umvr and the shared module that writes and reads EXR/TIFF/PNG with
// OpenImageIO (image_module.cpp). Debian's OpenImageIO loads about 260 shared libraries,
// so umvr loads it on the first image it writes or reads (module_loader.h), not at start-up.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace umvr {

struct ImageIoModule {
  // Write width*height RGBA pixels (uint8 when `bytes`, else float) to `file`, whose
  // extension picks the format; `intAttributes` go on the spec. Returns "" or why not.
  std::string (*write)(const std::string& file, int width, int height, const void* pixels, bool bytes,
                       const std::vector<std::pair<std::string, int>>& intAttributes);
  // Read `file` as float: width, height, channels and the pixels. Returns "" or why not.
  std::string (*read)(const std::string& file, int& width, int& height, int& channels, std::vector<float>& pixels);
};

inline constexpr const char* kImageIoSymbol = "umvrImageIo";

}  // namespace umvr
