// The renderer interface (ARCHITECTURE.md §3). Virtual calls happen once per frame, never per ray.
#pragma once
#include <string_view>

#include "image.h"
#include "integrator.h"
#include "memory.h"
#include "mesh.h"
#include "parallel.h"
#include "stats.h"
#include "view.h"

namespace umvr {

struct Capabilities {
  bool tets = true;
  bool hexes = false;
  bool robustDegeneracies = false;  // rays through vertices/edges/face planes handled exactly
  bool multithreaded = false;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual std::string_view name() const = 0;
  virtual Capabilities capabilities() const = 0;
  // View-independent preprocessing, timed apart. The mesh outlives the renderer.
  virtual void prepare(const Mesh& mesh, CountingResource& memory) = 0;
  // One frame into `image` (already sized to the view, cleared by the caller).
  virtual void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) = 0;
  virtual MemoryReport memory() const = 0;

  void setThreads(int n) { threads_ = n < 1 ? 1 : n; }
  int threads() const { return threads_; }
  // Render only this process's share of the pixels (several processes, one frame: MPI);
  // every process must be given the same thread count, so that they cut the frame alike.
  void setShare(FrameShare share) { share_ = share.parts < 1 ? FrameShare{} : share; }
  FrameShare share() const { return share_; }
  // The threads the frame is cut for: all of every process's threads.
  int cutThreads() const { return threads_ * share_.parts; }
  // Statistics that cost a frame memory traffic (VF-Ray's face-creation histogram: a counter
  // per face slot, reset every frame) are collected only in frames rendered with this on. The
  // harness renders those apart from the timed frames (`umvr run --statistics`), so that no
  // time or simulated miss in a result is a statistic's.
  void setStatistics(bool on) { statistics_ = on; }
  bool statistics() const { return statistics_; }
  // Whether setStatistics changes what a frame collects (a statistics frame is worth rendering).
  virtual bool hasStatistics() const { return false; }

 private:
  int threads_ = 1;
  FrameShare share_;
  bool statistics_ = false;
};

}  // namespace umvr
