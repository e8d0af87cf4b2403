// The OpenImageIO module (image_module.h): the only code that includes OpenImageIO.
#include <OpenImageIO/imageio.h>

#include "image_module.h"

namespace {

std::string write(const std::string& file, int width, int height, const void* pixels, bool bytes,
                  const std::vector<std::pair<std::string, int>>& intAttributes) {
  auto out = OIIO::ImageOutput::create(file);
  if (!out) return "cannot create an image writer: " + OIIO::geterror();
  const OIIO::TypeDesc type = bytes ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(width, height, 4, type);
  for (const auto& [name, value] : intAttributes) spec.attribute(name, value);
  if (out->open(file, spec) && out->write_image(type, pixels) && out->close()) return "";
  const std::string why = out->geterror();
  return why.empty() ? "write failed" : why;
}

std::string read(const std::string& file, int& width, int& height, int& channels, std::vector<float>& pixels) {
  auto in = OIIO::ImageInput::open(file);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height, channels = spec.nchannels;
  pixels.assign(std::size_t(width) * std::size_t(height) * std::size_t(channels), 0.0f);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) return in->geterror();
  return "";
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const umvr::ImageIoModule umvrImageIo{write, read};
