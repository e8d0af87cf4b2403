// Premultiplied RGBA float image, row 0 at the top (ARCHITECTURE.md §2). Background is
// transparent black. Written by extension: .exr and .tif keep float premultiplied RGBA,
// .pfm float premultiplied RGB (the format has no alpha), .png is 8-bit straight alpha with
// the colours as rendered (no transfer curve applied; viewers show them as sRGB values).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "integrator.h"

namespace umvr {

class Image {
 public:
  Image() = default;
  Image(int width, int height) { resize(width, height); }
  void resize(int width, int height);
  void clear();

  int width() const { return width_; }
  int height() const { return height_; }
  float* pixel(int i, int j) { return &rgba_[(std::size_t(j) * width_ + i) * 4]; }
  const float* pixel(int i, int j) const { return &rgba_[(std::size_t(j) * width_ + i) * 4]; }
  void set(int i, int j, const Rgba& c) {
    float* p = pixel(i, j);
    p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b), p[3] = float(c.a);
  }
  std::size_t bytes() const { return rgba_.capacity() * sizeof(float); }
  const std::vector<float>& data() const { return rgba_; }
  std::size_t nanPixels() const;

  // Composite over an opaque background colour (premultiplied "over"): alpha becomes 1.
  void compositeOver(double r, double g, double b);

  // Write atomically (atomic_file.h); throws InputError for an unknown extension or an
  // unwritable path, naming the system's reason.
  void write(const std::string& path) const;
  // Float RGBA, premultiplied as stored (OpenImageIO associates a PNG's alpha on reading);
  // a header claiming more than kMaxImagePixels, or more pixels than a PFM holds, is refused
  // before anything is allocated.
  static Image read(const std::string& path);
  // 8-bit straight alpha, rounded: the bytes a PNG holds.
  std::vector<unsigned char> straightAlpha8() const;

  static constexpr std::uint64_t kMaxImagePixels = 1ull << 28;

 private:
  std::string encodePfm() const;
  void writeOiio(const std::string& path, const std::string& ext) const;

  int width_ = 0, height_ = 0;
  std::vector<float> rgba_;
};

// Largest per-channel absolute difference (images of different sizes: throws InputError).
double maxAbsDifference(const Image& a, const Image& b);
// Count of pixels whose largest channel difference exceeds `threshold`.
std::size_t pixelsOver(const Image& a, const Image& b, double threshold);

// The extensions `write` accepts, for option validation before any work is done.
bool isImageExtension(const std::string& path);

}  // namespace umvr
