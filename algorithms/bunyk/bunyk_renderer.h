// The Bunyk renderer, templated on the precision of the per-frame structures (view-space
// vertices, face parameters, entry depths): float by default, as in the original.
#pragma once
#include <memory>
#include <memory_resource>
#include <vector>

#include "../common/face_params.h"
#include "../common/renderer.h"
#include "bunyk_topology.h"

namespace umvr {

// One entry intersection of a pixel ray with a visible boundary face.
template <class Real>
struct BunykEntry {
  Real depth;
  std::uint32_t face;
};

// Per-frame structures, constructed once on the CountingResource and refilled every frame.
template <class Real>
struct BunykFrame {
  explicit BunykFrame(CountingResource& memory)
      : viewVertices(memory.named("viewVertices")),
        pixelEntryOffsets(memory.named("pixelEntryOffsets")),
        pixelEntries(memory.named("pixelEntries")) {}
  std::pmr::vector<ViewPoint<Real>> viewVertices;   // every vertex in view space
  std::pmr::vector<std::uint32_t> pixelEntryOffsets; // pixels + 1
  std::pmr::vector<BunykEntry<Real>> pixelEntries;   // each pixel's entries, by depth
};

template <class Real>
class BunykRenderer final : public Renderer {
 public:
  explicit BunykRenderer(bool nearestOnly) : nearestOnly_(nearestOnly) {}
  std::string_view name() const override { return "bunyk"; }
  Capabilities capabilities() const override { return {true, true, false, true}; }
  void prepare(const Mesh& mesh, CountingResource& memory) override;
  void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) override;
  MemoryReport memory() const override;

 private:
  void buildFrame(const View& view, FrameStats& stats);
  void buildEntries(int width, int height, FrameStats& stats);

  bool nearestOnly_;
  const Mesh* mesh_ = nullptr;
  std::unique_ptr<BunykTopology<Real>> topology_;
  std::unique_ptr<BunykFrame<Real>> frame_;
  // Peaks seen per per-frame structure and of their sum with the persistent ones.
  std::uint64_t peakViewVertices_ = 0, peakOffsets_ = 0, peakEntries_ = 0;
  std::uint64_t peakTotalBytes_ = 0;
};

}  // namespace umvr
