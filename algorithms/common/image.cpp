#include "image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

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
  // OpenImageIO picks the format from the name, so keep the extension on the temporary.
  const std::filesystem::path target(path);
  const std::filesystem::path tmp =
      target.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + target.filename().string());
  if (ext == ".pfm") {
    writePfm(tmp.string(), path);
  } else {
    writeOiio(tmp.string(), path, ext);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write image: " + ec.message());
  }
}

// PFM holds 1 or 3 channels (Debian's OpenImageIO 2.4 reads it but has no writer): write the
// premultiplied RGB ourselves, little-endian, rows bottom to top as the format says.
void Image::writePfm(const std::string& tmp, const std::string& path) const {
  std::ofstream f(tmp, std::ios::binary);
  f << "PF\n" << width_ << " " << height_ << "\n-1.0\n";
  std::vector<float> row(std::size_t(width_) * 3);
  for (int j = height_ - 1; j >= 0; --j) {
    for (int i = 0; i < width_; ++i)
      for (int c = 0; c < 3; ++c) row[std::size_t(i) * 3 + c] = pixel(i, j)[c];
    f.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size() * sizeof(float)));
  }
  if (!f.flush()) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write image");
  }
}

void Image::writeOiio(const std::string& tmpName, const std::string& path, const std::string& ext) const {
  const std::filesystem::path tmp(tmpName);
  const ImageIoModule& io = imageIo(path);
  std::string why;
  if (ext == ".png") {
    // 8-bit straight alpha: un-premultiply, clamp, round.
    std::vector<unsigned char> px(rgba_.size());
    for (std::size_t p = 0; p < rgba_.size(); p += 4) {
      const float a = rgba_[p + 3];
      for (int c = 0; c < 3; ++c) {
        const float v = a > 0 ? rgba_[p + c] / a : 0.0f;
        px[p + c] = (unsigned char)std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f);
      }
      px[p + 3] = (unsigned char)std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f);
    }
    why = io.write(tmp.string(), width_, height_, px.data(), true, {});
  } else {
    why = io.write(tmp.string(), width_, height_, rgba_.data(), false, {{"oiio:UnassociatedAlpha", 0}});
  }
  if (!why.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write image: " + why);
  }
}

Image Image::read(const std::string& path) {
  int w = 0, h = 0, nc = 0;
  std::vector<float> px;
  const std::string why = imageIo(path).read(path, w, h, nc, px);
  if (!why.empty()) throw InputError(path + ": cannot read image: " + why);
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
