// zsweep — ZSweep cell projection (Farias, Mitchell, Silva 2000), ARCHITECTURE.md §4. A plane
// sweeps the vertices in view-depth order, projecting each vertex's faces into per-pixel
// intersection lists that are composited lazily. See zsweep.cpp for the structures and
// README.md for the deviations from the paper and the measurements.
#pragma once
#include <memory>
#include <memory_resource>
#include <vector>

#include "../common/face_params.h"
#include "../common/options.h"
#include "../common/renderer.h"
#include "face_table.h"
#include "pixel_lists.h"

namespace umvr {

// When the pending units are composited. `Target` is the paper's delayed compositing; the
// others exist to show that the image does not depend on the schedule.
enum class ZSweepFlush { Target, EveryVertex, End };

class ZSweepRenderer final : public Renderer {
 public:
  // bands: row bands swept one after the other (README.md, Bands); 0 is one band on one
  // thread (the paper's whole-screen sweep) and four per thread on more. bandPixels > 0:
  // bands of bandPixels / width rows instead (at least one; the last may be shorter).
  explicit ZSweepRenderer(ZSweepFlush flush = ZSweepFlush::Target, int bands = 0, int bandPixels = 0)
      : flush_(flush), bands_(bands), bandPixels_(bandPixels) {}
  std::string_view name() const override { return "zsweep"; }
  Capabilities capabilities() const override { return {true, true, true, true}; }
  void prepare(const Mesh& mesh, CountingResource& memory) override;
  void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) override;
  MemoryReport memory() const override;

 private:
  struct RowSpan {
    std::int32_t j0, j1;
  };
  struct SweepKey {
    double z;
    std::uint32_t vertex;
  };
  // Per-frame structures, constructed in prepare() on the CountingResource and reused.
  struct Frame {
    explicit Frame(CountingResource& m)
        : memory(m), viewVertices(m.named("viewVertices")), sweepOrder(m.named("sweepOrder")),
          faceProjected(m.named("faceProjected")), starRows(m.named("starRows")) {
      pixels.push_back(std::make_unique<zsweep::PixelLists>(m));
    }
    CountingResource& memory;
    std::pmr::vector<ViewPoint<double>> viewVertices;
    std::pmr::vector<SweepKey> sweepOrder;
    std::pmr::vector<std::uint8_t> faceProjected;
    // With bands: per vertex, the first and last pixel row its faces can cover, so that a
    // band skips the vertices whose faces cannot reach it.
    std::pmr::vector<RowSpan> starRows;
    // One per thread: the pixel lists of the tile the thread sweeps (the whole image with
    // one thread).
    std::vector<std::unique_ptr<zsweep::PixelLists>> pixels;
  };
  // What one tile's sweep counted, summed over a thread's tiles.
  struct SweepCounters {
    std::uint64_t flushes = 0, touched = 0, units = 0, peakListBytes = 0;
    std::uint32_t maxLength = 0;
  };

  void sortVertices();
  void findStarRows(int height);
  double farthestNeighbourDepth(std::uint32_t vertex) const;
  bool firstInSweep(std::uint32_t vertex, std::uint32_t face) const;
  void sweepTile(const PixelRange& tile, std::size_t tilePixels, bool alone, const Integrator& integrator,
                 zsweep::PixelLists& pixels, Image& image, SweepCounters& counters, FrameStats& stats);
  void projectFace(std::uint32_t face, const PixelRange& tile, int width, int height, zsweep::PixelLists& pixels,
                   FrameStats& stats);

  ZSweepFlush flush_;
  int bands_;
  int bandPixels_;
  const Mesh* mesh_ = nullptr;
  std::unique_ptr<zsweep::FaceTable> faces_;
  std::unique_ptr<Frame> frame_;
  std::uint64_t peakTotalBytes_ = 0;
};

// Options: flush=target (default, the paper's target-z) | vertex | end; bands=N (0..4096,
// default 0: the paper's whole screen on one thread, 4 bands per thread on more); bandPixels=N
// (0..2^28, default 0: off): bands of N / width rows, as many as the image needs (not with
// bands; README.md, Bands).
std::unique_ptr<Renderer> makeZSweep(Options& options);

}  // namespace umvr
