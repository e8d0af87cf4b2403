#include "stats.h"

#include <algorithm>

namespace umvr {

void FrameStats::addHistogram(std::uint64_t k, std::uint64_t faces) {
  if (faceCreationHistogram.size() <= k) faceCreationHistogram.resize(k + 1, 0);
  faceCreationHistogram[k] += faces;
}

void FrameStats::add(const FrameStats& o) {
  rays += o.rays;
  cellSteps += o.cellSteps;
  segments += o.segments;
  facesCreated += o.facesCreated;
  for (std::size_t k = 0; k < o.faceCreationHistogram.size(); ++k) addHistogram(k, o.faceCreationHistogram[k]);
  degenerateEvents += o.degenerateEvents;
  unresolvedPixels += o.unresolvedPixels;
  nanPixels += o.nanPixels;
  threads = std::max(threads, o.threads);
  for (const auto& [k, v] : o.extra) {
    // Names starting with "max" combine by maximum, the rest by sum.
    if (k.rfind("max", 0) == 0) extra[k] = std::max(extra[k], v);
    else extra[k] += v;
  }
}

}  // namespace umvr
