#include "image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "error.h"
#include "image_module.h"
#include "module_loader.h"

namespace umvr {
namespace {

// OpenImageIO is loaded on the first image written or read (image_module.h).
const ImageIoModule& imageIo(const std::string& path) {
  static const auto* io = static_cast<const ImageIoModule*>(moduleSymbol("umvr_image_io", kImageIoSymbol, path));
  return *io;
}

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

bool isImageExtension(const std::string& path) {
  const std::string e = extensionOf(path);
  return e == ".png" || e == ".exr" || e == ".pfm" || e == ".tif" || e == ".tiff";
}

void Image::resize(int w, int h) {
  width_ = w;
  height_ = h;
  rgba_.assign(std::size_t(w) * h * 4, 0.0f);
}

void Image::clear() { std::fill(rgba_.begin(), rgba_.end(), 0.0f); }

std::size_t Image::nanPixels() const {
  std::size_t n = 0;
  for (std::size_t p = 0; p < rgba_.size(); p += 4)
    if (!std::isfinite(rgba_[p]) || !std::isfinite(rgba_[p + 1]) || !std::isfinite(rgba_[p + 2]) ||
        !std::isfinite(rgba_[p + 3]))
      ++n;
  return n;
}

void Image::write(const std::string& path) const {
  const std::string ext = extensionOf(path);
  if (!isImageExtension(path))
    throw InputError("--out: unknown image extension '" + ext + "' in " + path + " (png, exr, pfm, tif)");
  if (ext == ".pfm") writeFileAtomic(path, encodePfm(), "image");
  else writeOiio(path, ext);
}

// PFM holds 1 or 3 channels (Debian's OpenImageIO 2.4 reads it but has no writer): write the
// premultiplied RGB ourselves, little-endian, rows bottom to top as the format says.
std::string Image::encodePfm() const {
  std::string out = "PF\n" + std::to_string(width_) + " " + std::to_string(height_) + "\n-1.0\n";
  std::vector<float> row(std::size_t(width_) * 3);
  for (int j = height_ - 1; j >= 0; --j) {
    for (int i = 0; i < width_; ++i)
      for (int c = 0; c < 3; ++c) row[std::size_t(i) * 3 + c] = pixel(i, j)[c];
    out.append(reinterpret_cast<const char*>(row.data()), row.size() * sizeof(float));
  }
  return out;
}

std::vector<unsigned char> Image::straightAlpha8() const {
  std::vector<unsigned char> px(rgba_.size());
  for (std::size_t p = 0; p < rgba_.size(); p += 4) {
    const float a = rgba_[p + 3];
    for (int c = 0; c < 3; ++c) {
      const float v = a > 0 ? rgba_[p + c] / a : 0.0f;
      px[p + c] = (unsigned char)std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f);
    }
    px[p + 3] = (unsigned char)std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f);
  }
  return px;
}

// PNG and EXR are encoded in memory so that every byte reaches the disk through the one
// checked writer; TIFF (no in-memory output) writes the temporary itself.
void Image::writeOiio(const std::string& path, const std::string& ext) const {
  const std::string tmp = temporaryPathFor(path);
  std::vector<unsigned char> encoded;
  bool inMemory = false;
  std::string why;
  if (ext == ".png") {
    // 8-bit straight alpha, converted here; the attribute tells OpenImageIO not to
    // un-premultiply a second time.
    const std::vector<unsigned char> px = straightAlpha8();
    why = imageIo(path).write(tmp, width_, height_, px.data(), true, {{"oiio:UnassociatedAlpha", 1}}, encoded, inMemory);
  } else {
    why = imageIo(path).write(tmp, width_, height_, rgba_.data(), false, {{"oiio:UnassociatedAlpha", 0}}, encoded,
                              inMemory);
  }
  if (!why.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write image: " + why);
  }
  if (inMemory)
    writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()), "image");
  else
    commitTemporary(tmp, path, "image");
}

void Image::compositeOver(double r, double g, double b) {
  for (std::size_t p = 0; p < rgba_.size(); p += 4) {
    const float t = 1.0f - rgba_[p + 3];
    rgba_[p] += t * float(r);
    rgba_[p + 1] += t * float(g);
    rgba_[p + 2] += t * float(b);
    rgba_[p + 3] = 1.0f;
  }
}

// Check the size a header claims before allocating for it: a small file must not make us
// reserve gigabytes (the same cap as --size); an uncompressed PFM must hold every float.
static std::string checkImageHeader(const std::string& path, int w, int h, int nc) {
  const std::uint64_t pixels = std::uint64_t(std::max(w, 0)) * std::uint64_t(std::max(h, 0));
  if (w <= 0 || h <= 0 || nc <= 0 || nc > 64 || pixels > Image::kMaxImagePixels)
    return "the header claims a " + std::to_string(w) + "x" + std::to_string(h) + " image of " + std::to_string(nc) +
           " channels (at most 2^28 pixels are read)";
  if (extensionOf(path) == ".pfm") {
    std::error_code ec;
    const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
    const std::uint64_t needed = pixels * std::uint64_t(nc) * sizeof(float);
    if (ec || fileBytes < needed)
      return "truncated: a " + std::to_string(w) + "x" + std::to_string(h) + " PFM needs " + std::to_string(needed) +
             " bytes of pixels, the file has " + std::to_string(fileBytes);
  }
  return "";
}

Image Image::read(const std::string& path) {
  int w = 0, h = 0, nc = 0;
  std::vector<float> px;
  const std::string why = imageIo(path).read(path, w, h, nc, px, checkImageHeader);
  if (!why.empty()) throw InputError(path + ": " + (why.starts_with("the header") || why.starts_with("truncated") ? why : "cannot read image: " + why));
  Image img(w, h);
  for (std::size_t i = 0, n = std::size_t(w) * h; i < n; ++i) {
    for (int c = 0; c < 4; ++c) {
      float v = c < nc ? px[i * nc + c] : (c == 3 ? 1.0f : 0.0f);
      if (nc == 1 && c < 3) v = px[i];
      img.rgba_[i * 4 + c] = v;
    }
  }
  return img;
}

double maxAbsDifference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw InputError("images differ in size: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                     " and " + std::to_string(b.width()) + "x" + std::to_string(b.height()));
  double m = 0;
  for (std::size_t i = 0; i < a.data().size(); ++i) {
    const double d = std::fabs(double(a.data()[i]) - double(b.data()[i]));
    if (std::isnan(d)) return INFINITY;
    m = std::max(m, d);
  }
  return m;
}

std::size_t pixelsOver(const Image& a, const Image& b, double threshold) {
  maxAbsDifference(a, b);  // size check
  std::size_t n = 0;
  for (std::size_t p = 0; p < a.data().size(); p += 4) {
    double m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::fabs(double(a.data()[p + c]) - double(b.data()[p + c])));
    if (!(m <= threshold)) ++n;
  }
  return n;
}

}  // namespace umvr
