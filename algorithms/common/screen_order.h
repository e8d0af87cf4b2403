// The order in which the renderers visit the pixels of an image (and VF-Ray its visible
// faces): square blocks of kScreenBlock × kScreenBlock pixels, the blocks row-major, the
// pixels of a block row-major. Consecutive rays are then neighbours in both directions, so they
// cross mostly the same cells, faces and vertices while those are still in the caches; in
// scanline order a ray's neighbour in the row above was cast a whole image row earlier. The
// order changes no image (every pixel's result depends on its own ray only, and VF-Ray sorts a
// pixel's pieces by depth) and no structure's size. Measured in results/perf.md ("Stop 16").
#pragma once
#include <algorithm>
#include <cstdint>

#include "view.h"

namespace umvr {

inline constexpr int kScreenBlock = 8;

// f(i, j) for every pixel of `r` (coordinates >= 0) in screen order. The blocks are the
// image's (aligned to multiples of kScreenBlock), so a tile or a face's box is visited in the
// whole image's order.
template <class F>
void forEachPixelInScreenOrder(const PixelRange& r, F&& f) {
  for (int bj = r.j0 - r.j0 % kScreenBlock; bj <= r.j1; bj += kScreenBlock) {
    const int j0 = std::max(r.j0, bj), j1 = std::min(r.j1, bj + kScreenBlock - 1);
    for (int bi = r.i0 - r.i0 % kScreenBlock; bi <= r.i1; bi += kScreenBlock) {
      const int i0 = std::max(r.i0, bi), i1 = std::min(r.i1, bi + kScreenBlock - 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) f(i, j);
    }
  }
}

// Where pixel (i, j) of an image `imageWidth` wide comes in screen order: keys increase in the
// order forEachPixelInScreenOrder visits the whole image. Below 2^32 for every image the suite
// accepts (Image::kMaxImagePixels = 2^28: at most (w + 7)(h + 7) keys).
inline std::uint32_t screenOrderKey(int i, int j, int imageWidth) {
  const std::uint32_t blocksPerRow = std::uint32_t((imageWidth + kScreenBlock - 1) / kScreenBlock);
  const std::uint32_t block = std::uint32_t(j / kScreenBlock) * blocksPerRow + std::uint32_t(i / kScreenBlock);
  return (block * kScreenBlock + std::uint32_t(j % kScreenBlock)) * kScreenBlock + std::uint32_t(i % kScreenBlock);
}

}  // namespace umvr
