// The OpenImageIO module (image_module.h): the only code that includes OpenImageIO.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image_module.h"

namespace {

std::string write(const std::string& file, int width, int height, const void* pixels, bool bytes,
                  const std::vector<std::pair<std::string, int>>& intAttributes, std::vector<unsigned char>& encoded,
                  bool& inMemory) {
  auto out = OIIO::ImageOutput::create(file);
  if (!out) return "cannot create an image writer: " + OIIO::geterror();
  // Encode in memory where the format allows it: libpng's own file writes ignore a full disk.
  OIIO::Filesystem::IOVecOutput memory;
  inMemory = out->supports("ioproxy");
  if (inMemory) out->set_ioproxy(&memory);
  const OIIO::TypeDesc type = bytes ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(width, height, 4, type);
  for (const auto& [name, value] : intAttributes) spec.attribute(name, value);
  if (!(out->open(file, spec) && out->write_image(type, pixels) && out->close())) {
    const std::string why = out->geterror();
    return why.empty() ? "the image writer failed" : why;
  }
  out.reset();
  if (inMemory) encoded = memory.buffer();
  return "";
}

std::string read(const std::string& file, int& width, int& height, int& channels, std::vector<float>& pixels,
                 std::string (*checkHeader)(const std::string&, int, int, int)) {
  auto in = OIIO::ImageInput::open(file);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height, channels = spec.nchannels;
  if (std::string why = checkHeader(file, width, height, channels); !why.empty()) return why;
  pixels.assign(std::size_t(width) * std::size_t(height) * std::size_t(channels), 0.0f);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    const std::string why = in->geterror();
    return why.empty() ? "the pixel data cannot be decoded" : why;
  }
  return "";
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const umvr::ImageIoModule umvrImageIo{write, read};
