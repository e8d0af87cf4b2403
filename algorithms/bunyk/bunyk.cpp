// bunyk — R. Bunyk, A. Kaufman, C. T. Silva, "Simple, Fast, and Robust Ray Casting of
// Irregular Grids", Scientific Visualization (Dagstuhl '97), IEEE, 2000, pp. 30–36.
//
// Structures (Blunt Fin: 187,395 tets, 40,960 vertices, 381,548 faces; float / double):
//   persistent (prepare)
//     faces              unique triangles: 3 vertex ids, 12 B/face                24.4 B/tet
//     faceRecords        per face: the 2 cells (set here) and the depth and scalar
//                        planes (refilled every frame), 32 / 56 B/face       65.2 / 114.0 B/tet
//     cellFaces          each cell's face indices (4 per tet, 12 per hex)         16.0 B/tet
//     referredByOffsets  per vertex, offset into referredByFaces, 4 B/vertex       0.9 B/tet
//     referredByFaces    the faces using each vertex, 3 per face, 12 B/face       24.4 B/tet
//   per frame (render)
//     viewVertices       every vertex in view space, 12 / 24 B/vertex        2.6 / 5.2 B/tet
//     pixelEntryOffsets  per pixel, offset into pixelEntries                     4 B/pixel
//     pixelEntries       entries (depth, face) sorted by depth, 8 / 16 B   2.2 / 4.4 B/pixel
//                        (0.27 entries per pixel on the Blunt Fin at 512²)
//   Float is the default, as in the original.
//
// Method: per frame, parameterise every face, project every visible boundary face (n·d < 0)
// and record (depth, face) in the list of each pixel whose centre its projection contains
// (closed test); sort each list by depth. For each pixel (in the shared screen order,
// screen_order.h), for each entry beyond the last boundary exit, walk cell to cell: the exit
// is the nearest intersection at or beyond the current depth among the cell's other faces
// whose projection contains the pixel; hand the segment to the shared integrator; across an
// interior exit continue in the neighbour, after a boundary exit go on with the next entry
// beyond it.
//
// Deviations from the paper (README.md has the measurements): triangular faces only (a hex
// quad is split as ARCHITECTURE.md says, so a hex has 12 faces); the shared Integrator instead of
// the paper's; per-pixel lists are contiguous arrays filled in two passes (count, fill)
// rather than linked lists; a face's planes and its two cells are one 32 B record
// (faceRecords, allocated in prepare, planes refilled per frame) beside its vertex ids; edge
// functions are evaluated on the vertices relative to the pixel centre, exactly antisymmetric,
// so that faces sharing an edge agree; the default exit rule
// (exit=progress) takes a candidate at the current depth (a zero-length step through a grazed
// edge or vertex) only when none lies beyond it, exit=nearest is the paper's rule as written;
// ties and zero edge functions are counted as degenerate events, never resolved; a walk that finds no exit,
// exceeds 2·cells + 64 steps or stalls for 64 steps ends its ray and counts as unresolved.
#include "bunyk.h"

#include <algorithm>
#include <vector>

#include "../common/cell_topology.h"
#include "../common/parallel.h"
#include "../common/screen_order.h"
#include "bunyk_renderer.h"
#include "bunyk_walk.h"

namespace umvr {
namespace {

// Size v to n elements, reallocating to exactly n when it must grow (a growing pmr vector
// would otherwise hold old and new blocks, and more than n, at once).
template <class Vec>
void sizeExactly(Vec& v, std::size_t n) {
  if (v.capacity() < n) {
    {
      Vec empty(v.get_allocator());
      v.swap(empty);
    }  // the old block is released here, before the new one is taken
    v.reserve(n);
  }
  v.resize(n);
}

}  // namespace

template <class Real>
void BunykRenderer<Real>::prepare(const Mesh& mesh, CountingResource& memory) {
  mesh_ = &mesh;
  frame_.reset();
  topology_.reset();
  topology_ = std::make_unique<BunykTopology<Real>>(memory);
  topology_->build(mesh);
  frame_ = std::make_unique<BunykFrame<Real>>(memory);
  peakViewVertices_ = peakOffsets_ = peakEntries_ = 0;
  peakTotalBytes_ = std::max(topology_->countPeakBytes, topology_->bytes());
}

template <class Real>
void BunykRenderer<Real>::buildFrame(const View& view, FrameStats& stats) {
  const Mesh& mesh = *mesh_;
  BunykFrame<Real>& fr = *frame_;
  const Camera camera(view);
  sizeExactly(fr.viewVertices, mesh.points.size());
  projectVertices<Real>(camera, mesh, fr.viewVertices);

  // Parameterise every face for this view, as the paper does before casting any ray.
  const auto& faces = topology_->faces;
  auto& records = topology_->records;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::uint32_t* v = faces[f].v;
    records[f].plane = makeFaceParams<Real>(fr.viewVertices[v[0]], fr.viewVertices[v[1]], fr.viewVertices[v[2]],
                                            Real(mesh.scalars[v[0]]), Real(mesh.scalars[v[1]]), Real(mesh.scalars[v[2]]));
  }
  stats.facesCreated += faces.size();
  buildEntries(view.imageWidth, view.imageHeight, stats);
}

template <class Real>
void BunykRenderer<Real>::buildEntries(int width, int height, FrameStats& stats) {
  BunykFrame<Real>& fr = *frame_;
  const auto& faces = topology_->faces;
  const auto& records = topology_->records;
  const auto& vv = fr.viewVertices;
  auto& offsets = fr.pixelEntryOffsets;
  auto& entries = fr.pixelEntries;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  sizeExactly(offsets, pixels + 1);
  std::fill(offsets.begin(), offsets.end(), 0u);

  // Visit each pixel centre inside each visible boundary face; `pass` 0 counts, 1 fills.
  std::uint64_t visible = 0, degenerate = 0;
  auto forEachEntry = [&](int pass) {
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const BunykFaceCells& cells = records[f].cells;
      if (!cells.boundary()) continue;
      const BunykFace& face = faces[f];
      const ViewPoint<Real> a = vv[face.v[0]], b = vv[face.v[1]], c = vv[face.v[2]];
      const Real det = bunykEdge(bunykRelative(a, c.u, c.v), bunykRelative(b, c.u, c.v));
      // The ascending order is outward for cell[0]: outward clockwise in (u, v) faces the viewer.
      const bool front = cells.cell[0] != kNoCell ? det < 0 : det > 0;
      if (det == 0 && pass == 0) ++degenerate;  // edge-on boundary face
      if (!front) continue;
      if (pass == 0) ++visible;
      PixelRange r;
      if (!pixelRange(double(std::min({a.u, b.u, c.u})), double(std::max({a.u, b.u, c.u})),
                      double(std::min({a.v, b.v, c.v})), double(std::max({a.v, b.v, c.v})), width, height, r))
        continue;
      for (int j = r.j0; j <= r.j1; ++j) {
        const Real pv = Real(j + 0.5);
        for (int i = r.i0; i <= r.i1; ++i) {
          const Real pu = Real(i + 0.5);
          // The walk's edge functions (on the vertices relative to the pixel centre).
          const BunykRel<Real> ra = bunykRelative(a, pu, pv), rb = bunykRelative(b, pu, pv),
                               rc = bunykRelative(c, pu, pv);
          const Real e0 = bunykEdge(ra, rb), e1 = bunykEdge(rb, rc), e2 = bunykEdge(rc, ra);
          if (!bunykInside(e0, e1, e2)) continue;
          const std::size_t pixel = std::size_t(j) * std::size_t(width) + std::size_t(i);
          if (pass == 0) {
            ++offsets[pixel + 1];
            degenerate += e0 == 0 || e1 == 0 || e2 == 0;
          } else {
            entries[offsets[pixel]++] = {records[f].plane.depthAt(Camera::pixelCenter(i, j)), std::uint32_t(f)};
          }
        }
      }
    }
  };
  forEachEntry(0);
  std::uint32_t maxPerPixel = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    maxPerPixel = std::max(maxPerPixel, offsets[p + 1]);
    offsets[p + 1] += offsets[p];
  }
  sizeExactly(entries, offsets[pixels]);
  // Fill with offsets[p] as p's cursor (it ends at p + 1's start), then shift back.
  forEachEntry(1);
  for (std::size_t p = pixels; p > 0; --p) offsets[p] = offsets[p - 1];
  offsets[0] = 0;
  // Sort each pixel's list by depth (short lists: insertion sort).
  for (std::size_t p = 0; p < pixels; ++p) {
    BunykEntry<Real>* e = entries.data() + offsets[p];
    const std::uint32_t n = offsets[p + 1] - offsets[p];
    for (std::uint32_t k = 1; k < n; ++k)
      for (std::uint32_t m = k; m > 0 && e[m].depth < e[m - 1].depth; --m) std::swap(e[m], e[m - 1]);
  }
  stats.degenerateEvents += degenerate;
  stats.extra["visibleFaces"] += double(visible);
  stats.extra["entries"] += double(entries.size());
  stats.extra["maxEntriesPerPixel"] = std::max(stats.extra["maxEntriesPerPixel"], double(maxPerPixel));
}

template <class Real>
void BunykRenderer<Real>::render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) {
  buildFrame(view, stats);
  const BunykFrame<Real>& fr = *frame_;
  peakViewVertices_ = std::max(peakViewVertices_, capacityBytes(fr.viewVertices));
  peakOffsets_ = std::max(peakOffsets_, capacityBytes(fr.pixelEntryOffsets));
  peakEntries_ = std::max(peakEntries_, capacityBytes(fr.pixelEntries));
  peakTotalBytes_ = std::max(peakTotalBytes_, memory().currentBytes());

  const BunykWalker<Real> walker(*mesh_, *topology_, fr, integrator, view.imageWidth, nearestOnly_);
  PerThread<FrameStats> perThread(threads());
  // Bands of image rows one screen block high, each in the shared screen order: the unit of
  // work handed to threads (and ranks) stays a whole-width strip, as the rows were.
  const TileGrid bands(view.imageWidth, view.imageHeight, view.imageWidth, kScreenBlock);
  stats.threads = parallelTiles(bands, share(), threads(), [&](const PixelRange& band, int t) {
    FrameStats& s = perThread[std::size_t(t)];
    forEachPixelInScreenOrder(band, [&](int i, int j) { image.set(i, j, walker.trace(i, j, s)); });
  });
  for (std::size_t t = 0; t < perThread.size(); ++t) stats.add(perThread[t]);
  stats.extra["boundaryFaces"] = double(topology_->boundaryFaces);
  stats.extra["faces"] = double(topology_->faces.size());
  stats.nanPixels = image.nanPixels();
}

template <class Real>
MemoryReport BunykRenderer<Real>::memory() const {
  MemoryReport r;
  if (!topology_) return r;
  const BunykTopology<Real>& t = *topology_;
  auto persistent = [](const char* name, const auto& v) {
    return MemoryEntry{name, Lifetime::Persistent, capacityBytes(v), capacityBytes(v)};
  };
  r.entries = {persistent("faces", t.faces), persistent("faceRecords", t.records), persistent("cellFaces", t.cellFaces),
               persistent("referredByOffsets", t.referredByOffsets), persistent("referredByFaces", t.referredByFaces),
               {"faceBuildScratch", Lifetime::Persistent, 0, t.scratchPeakBytes}};
  if (frame_) {
    const BunykFrame<Real>& f = *frame_;
    r.entries.push_back({"viewVertices", Lifetime::PerFrame, capacityBytes(f.viewVertices), peakViewVertices_});
    r.entries.push_back({"pixelEntryOffsets", Lifetime::PerFrame, capacityBytes(f.pixelEntryOffsets), peakOffsets_});
    r.entries.push_back({"pixelEntries", Lifetime::PerFrame, capacityBytes(f.pixelEntries), peakEntries_});
  }
  r.peakTotalBytes = peakTotalBytes_;
  return r;
}

template class BunykRenderer<float>;
template class BunykRenderer<double>;

std::unique_ptr<Renderer> makeBunyk(Options& options) {
  const bool isDouble = options.take("precision", "float", {"float", "double"}) == "double";
  const bool nearestOnly = options.take("exit", "progress", {"progress", "nearest"}) == "nearest";
  if (isDouble) return std::make_unique<BunykRenderer<double>>(nearestOnly);
  return std::make_unique<BunykRenderer<float>>(nearestOnly);
}

}  // namespace umvr
