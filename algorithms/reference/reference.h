// reference — the brute-force oracle (ARCHITECTURE.md §4). No connectivity: for each pixel ray,
// every cell whose projected bounding box holds the pixel centre (found through a 2-D bin
// grid) is clipped against the ray; the segments are sorted by entry depth and integrated.
// See reference.cpp for the structures and README.md for the deviations.
#pragma once
#include <memory>
#include <memory_resource>
#include <vector>

#include "../common/options.h"
#include "../common/renderer.h"

namespace umvr {

class ReferenceRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "reference"; }
  Capabilities capabilities() const override { return {true, true, true, true}; }
  void prepare(const Mesh& mesh, CountingResource& memory) override;
  void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) override;
  MemoryReport memory() const override;

  // Build the per-frame structures for `view` (render calls this), then trace single pixels
  // in full double precision (the closed-form tests use this; Image stores float).
  void beginFrame(const View& view);
  Rgba tracePixel(const Integrator& integrator, int i, int j, FrameStats& stats) const;

 private:
  struct Segment {
    long double zIn, zOut;
    double sIn, sOut;
  };
  void clipCell(std::uint32_t cell, P2 p, std::vector<Segment>& out, FrameStats& stats) const;

  const Mesh* mesh_ = nullptr;
  CountingResource* memory_ = nullptr;
  int width_ = 0, height_ = 0;
  // Per frame: view-space vertex positions (u, v in double for the shared predicates; depth
  // in long double), and the bin grid of cells by projected bounding box. Constructed in
  // prepare() on the CountingResource (a pmr container's resource is fixed at construction:
  // assigning a container made elsewhere would keep the default heap).
  struct Frame {
    explicit Frame(CountingResource& m)
        : uv(m.named("viewUV")), depth(m.named("viewDepth")), binStart(m.named("binStart")), binCells(m.named("binCells")) {}
    std::pmr::vector<P2> uv;
    std::pmr::vector<long double> depth;
    std::pmr::vector<std::uint32_t> binStart;
    std::pmr::vector<std::uint32_t> binCells;
  };
  std::unique_ptr<Frame> frame_;
  int binsX_ = 0, binsY_ = 0;
  std::uint64_t peakFrameBytes_ = 0;
};

std::unique_ptr<Renderer> makeReference(Options& options);

}  // namespace umvr
