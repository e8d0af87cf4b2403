// The renderer interface (ARCHITECTURE.md §3). Virtual calls happen once per frame, never per ray.
#pragma once
#include <string_view>

#include "image.h"
#include "integrator.h"
#include "memory.h"
#include "mesh.h"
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

 private:
  int threads_ = 1;
};

}  // namespace umvr
