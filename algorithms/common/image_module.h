// The boundary between umvr and the shared module that writes and reads EXR/TIFF/PNG with
// OpenImageIO (image_module.cpp). Debian's OpenImageIO loads about 260 shared libraries,
// so umvr loads it on the first image it writes or read (module_loader.h), not at start-up.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace umvr {

struct ImageIoModule {
  // Encode width*height RGBA pixels (uint8 when `bytes`, else float) in the format `file`'s
  // extension picks; `intAttributes` go on the spec. Where the format can be encoded in
  // memory (PNG, EXR) the bytes go to `encoded` and `inMemory` is set, so that the caller
  // writes them through its one checked writer; otherwise (TIFF) the module writes `file`
  // itself. Returns "" or why not.
  std::string (*write)(const std::string& file, int width, int height, const void* pixels, bool bytes,
                       const std::vector<std::pair<std::string, int>>& intAttributes,
                       std::vector<unsigned char>& encoded, bool& inMemory);
  // Read `file` as float: width, height, channels and the pixels. `checkHeader` sees the
  // header's claims before any pixel is allocated and returns "" or why they are refused.
  // Returns "" or why not.
  std::string (*read)(const std::string& file, int& width, int& height, int& channels, std::vector<float>& pixels,
                      std::string (*checkHeader)(const std::string& file, int width, int height, int channels));
};

inline constexpr const char* kImageIoSymbol = "umvrImageIo";

}  // namespace umvr
