// EME-Ray's "face store": none. Every time the walk (or the projection of a visible face)
// needs a face's parameters they are computed again from the view-space vertices, so no
// per-face memory is held at all; facesCreated counts these computations.
//
// In a statistics frame (Renderer::setStatistics, `umvr run --statistics`: outside the timed
// frames) a counter per cell triangle ("statsFaceCounts", 4 B per cell triangle; statistics
// only, not part of the algorithm) records how often each face was computed, for FrameStats'
// faceCreationHistogram. Other frames hold no counters and count nothing but facesCreated.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory_resource>
#include <string_view>
#include <vector>

#include "../common/memory.h"
#include "../common/options.h"
#include "../common/stats.h"
#include "../meray/cell_adjacency.h"
#include "../meray/discard_resize.h"
#include "../meray/face_context.h"

namespace umvr {

class EmeRayFaceRecompute {
 public:
  static constexpr std::string_view kAlgorithm = "emeray";
  static constexpr bool kHasStatistics = true;
  struct Config {};
  static Config takeOptions(Options&) { return {}; }
  // Nothing is stored, so there is nothing to share: each thread has its own (statistics only).
  static bool sharedByThreads(const Config&) { return false; }
  void setConcurrent(bool) {}

  EmeRayFaceRecompute(CountingResource& memory, Config) : counts_(memory.statistics("statsFaceCounts")) {}

  void beginFrame(const FaceContext& ctx, std::size_t cellFaces, bool statistics) {
    ctx_ = ctx;
    histogram_ = statistics;
    if (histogram_) {
      resizeDiscarding(counts_, cellFaces);
      std::fill(counts_.begin(), counts_.end(), 0u);
      peakCountBytes_ = std::max(peakCountBytes_, capacityBytes(counts_));
    } else {
      counts_.clear();
      counts_.shrink_to_fit();
    }
  }

  FaceParams<double> params(std::uint32_t cellFace, std::uint32_t across, const Tri& tri, FrameStats& stats) {
    ++stats.facesCreated;
    // A shared face is counted at its smaller cell-face index (kNoCell is larger than any).
    if (histogram_) ++counts_[std::min(cellFace, across)];
    return computeFaceParams(tri, ctx_);
  }

  void endFrame(FrameStats& stats) {
    stats.extra["faceStoreSize"] += 0;
    if (!histogram_) return;
    for (const std::uint32_t n : counts_)
      if (n) stats.addHistogram(n);
  }

  // The algorithm holds no face store; the counters are statistics, reported apart.
  std::uint64_t bytes() const { return 0; }
  std::uint64_t framePeakBytes() const { return 0; }
  std::uint64_t statisticsPeakBytes() const { return peakCountBytes_; }
  void addMemory(std::vector<MemoryEntry>& out) const {
    out.push_back({"statsFaceCounts", Lifetime::PerFrame, capacityBytes(counts_), peakCountBytes_, Account::Statistics});
  }

 private:
  bool histogram_ = false;
  FaceContext ctx_;
  std::pmr::vector<std::uint32_t> counts_;
  std::uint64_t peakCountBytes_ = 0;
};

}  // namespace umvr
