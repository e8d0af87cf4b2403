// Image comparison behind `umvr diff` and the accuracy reports (results/image-diffs.md,
// speed-vs-error, robustness): error statistics over premultiplied RGBA floats and a
// log-scaled false-colour heatmap of the per-pixel difference.
//
// Definitions (all over the four premultiplied channels, in double):
//   maxAbs  = max |a - b| over every channel of every pixel (NaN anywhere -> +inf),
//   meanAbs = mean |a - b|, rms = sqrt(mean (a - b)^2) over finite channel pairs,
//   psnrDb  = 20 log10(1 / rms) (peak 1: premultiplied values live in [0, 1]); +inf when rms = 0,
//   pixels over T = pixels whose largest channel difference exceeds T (a NaN pixel is over).
// Header-only so that the harness test can use it without linking the umvr executable.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"

namespace umvr {

struct ThresholdCount {
  double threshold = 0;
  std::uint64_t pixels = 0;
  std::uint64_t pixelsInMask = 0;  // of those, the pixels where the optional mask is set
};

struct ImageDiff {
  int width = 0, height = 0;
  double maxAbs = 0, meanAbs = 0, rms = 0;
  double psnrDb = std::numeric_limits<double>::infinity();
  int maxI = -1, maxJ = -1;  // pixel of the largest difference (-1 when the images are equal)
  std::uint64_t nanPixelsA = 0, nanPixelsB = 0;
  std::vector<ThresholdCount> over;  // one per requested threshold, in request order
};

inline bool pixelFinite(const float* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(p[3]);
}

// Largest channel difference of pixel (i, j); NaN when either pixel is not finite.
inline double pixelDifference(const Image& a, const Image& b, int i, int j) {
  const float* pa = a.pixel(i, j);
  const float* pb = b.pixel(i, j);
  if (!pixelFinite(pa) || !pixelFinite(pb)) return std::numeric_limits<double>::quiet_NaN();
  double m = 0;
  for (int c = 0; c < 4; ++c) m = std::max(m, std::fabs(double(pa[c]) - double(pb[c])));
  return m;
}

inline void requireSameSize(const Image& a, const Image& b, const std::string& nameA, const std::string& nameB) {
  if (a.width() != b.width() || a.height() != b.height())
    throw InputError("image sizes differ: " + nameA + " is " + std::to_string(a.width()) + "x" +
                     std::to_string(a.height()) + ", " + nameB + " is " + std::to_string(b.width()) + "x" +
                     std::to_string(b.height()));
}

// `mask`, when given, is one byte per pixel (row-major, the images' size): the threshold
// counts also say how many of their pixels lie where it is non-zero (`umvr folds`).
inline ImageDiff compareImages(const Image& a, const Image& b, const std::vector<double>& thresholds,
                               const std::string& nameA = "A", const std::string& nameB = "B",
                               const std::vector<std::uint8_t>* mask = nullptr) {
  requireSameSize(a, b, nameA, nameB);
  if (mask && mask->size() != std::size_t(a.width()) * std::size_t(a.height()))
    throw InputError("difference mask of " + std::to_string(mask->size()) + " pixels for " + nameA + " of " +
                     std::to_string(a.width()) + "x" + std::to_string(a.height()));
  ImageDiff d;
  d.width = a.width();
  d.height = a.height();
  for (double t : thresholds) d.over.push_back({t, 0});
  double sumAbs = 0, sumSq = 0;
  std::uint64_t finiteChannels = 0;
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) {
      const float* pa = a.pixel(i, j);
      const float* pb = b.pixel(i, j);
      const bool finiteA = pixelFinite(pa), finiteB = pixelFinite(pb);
      d.nanPixelsA += !finiteA;
      d.nanPixelsB += !finiteB;
      double m = 0;
      if (finiteA && finiteB) {
        for (int c = 0; c < 4; ++c) {
          const double e = std::fabs(double(pa[c]) - double(pb[c]));
          sumAbs += e;
          sumSq += e * e;
          m = std::max(m, e);
        }
        finiteChannels += 4;
      } else {
        m = std::numeric_limits<double>::infinity();
      }
      if (m > d.maxAbs) d.maxAbs = m, d.maxI = i, d.maxJ = j;
      const bool masked = mask && (*mask)[std::size_t(j) * std::size_t(a.width()) + std::size_t(i)];
      for (auto& o : d.over) {
        o.pixels += m > o.threshold;
        o.pixelsInMask += masked && m > o.threshold;
      }
    }
  if (finiteChannels) {
    d.meanAbs = sumAbs / double(finiteChannels);
    d.rms = std::sqrt(sumSq / double(finiteChannels));
  }
  d.psnrDb = d.rms > 0 ? 20.0 * std::log10(1.0 / d.rms) : std::numeric_limits<double>::infinity();
  return d;
}

// False-colour heatmap of the per-pixel difference on a log scale: black where the images
// agree exactly, then dark blue (difference = minDifference) through red to pale yellow
// (difference >= 1); magenta where a pixel is NaN/inf.
// The result is opaque (alpha 1) so the PNG shows the colours as they are.
inline Image differenceHeatmap(const Image& a, const Image& b, double minDifference = 1e-8) {
  requireSameSize(a, b, "A", "B");
  struct Stop {
    double t, r, g, b;
  };
  // An inferno-like ramp: perceptually ordered, readable in grey.
  static constexpr Stop kRamp[] = {{0.00, 0.05, 0.03, 0.35}, {0.25, 0.35, 0.05, 0.55}, {0.50, 0.80, 0.20, 0.35},
                                   {0.75, 0.98, 0.55, 0.10}, {1.00, 1.00, 1.00, 0.65}};
  const double lo = std::log10(minDifference);
  Image out(a.width(), a.height());
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) {
      const double e = pixelDifference(a, b, i, j);
      Rgba c{0, 0, 0, 1};
      if (std::isnan(e)) {
        c = {1, 0, 1, 1};
      } else if (e > 0) {
        const double t = std::clamp((std::log10(e) - lo) / -lo, 0.0, 1.0);
        int k = 0;
        while (k < 3 && t > kRamp[k + 1].t) ++k;
        const double f = (t - kRamp[k].t) / (kRamp[k + 1].t - kRamp[k].t);
        c = {kRamp[k].r + f * (kRamp[k + 1].r - kRamp[k].r), kRamp[k].g + f * (kRamp[k + 1].g - kRamp[k].g),
             kRamp[k].b + f * (kRamp[k + 1].b - kRamp[k].b), 1};
      }
      out.set(i, j, c);
    }
  return out;
}

}  // namespace umvr
