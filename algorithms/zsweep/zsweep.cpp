// ZSweep: R. Farias, J. S. B. Mitchell, C. T. Silva, "ZSWEEP: An Efficient and Exact
// Projection Algorithm for Unstructured Volume Rendering", Proc. IEEE/ACM Volume
// Visualization and Graphics Symposium 2000, pp. 91–99.
//
// A plane sweeps the vertices front to back. Reaching a vertex, it projects the vertex's
// incident faces that are not projected yet: each covered pixel centre receives an
// intersection unit (depth, scalar, boundary entry/exit or interior) in its depth-ordered
// list. Compositing is delayed: target-z is the largest depth among the neighbours of the
// vertex at which compositing last happened, and when the sweep passes it, every pixel
// composites its units shallower than the sweep plane, keeping the last as the start of its
// next segment. No face that is not yet projected can reach in front of the sweep plane, so
// every composited segment is final.
//
// Structures (B = bytes; Blunt Fin figures in README.md):
//   faces            persistent  16 B/face: sorted vertex ids + boundary/orientation flags
//   faceUseSets      persistent  4 B/vertex offsets + 12 B/face (each face in 3 use sets)
//   faceBuildScratch prepare     16 B per cell triangle, freed before prepare returns
//   viewVertices     per frame   24 B/vertex: view-space u, v, depth
//   sweepOrder       per frame   16 B/vertex: (depth, vertex) sorted front to back
//   faceProjected    per frame   1 B/face: the face was projected this frame
//   pixelLists       per frame   16 B/pixel list header + 4 B/pixel dirty list + the unit
//                                pool: 24 B per unit + 4 B free-stack slot, in chunks of
//                                16384 units; consumed units are recycled
//   (the segments are composited into the frame buffer, the image, as in the paper: no
//   colour store per pixel of its own)
//
// Deviations from the paper (README.md explains each):
//  - Coverage is decided by the suite's exact, symbolically perturbed predicate
//    (triangleHit) at pixel centres, as in every ray caster here, instead of a scan
//    converter's fill rule; so a pixel ray's units are exactly its cell crossings.
//  - Unit depths and scalars are clamped to their face's vertex range, which keeps a unit
//    of a not yet projected face from landing in front of the sweep plane.
//  - Empty space is decided by a count of boundary entries minus exits, not by the flag of
//    one unit, so that units at equal depth (rays through vertices and edges) may come in
//    any order without opening or closing a segment wrongly.
//  - Flushing visits a dirty list of the pixels with pending units instead of rescanning
//    the screen region the projected faces covered.
//  - Orthographic views only, double precision, one thread; faces are triangles (a hex
//    quad split along the diagonal through its smallest vertex id, ARCHITECTURE.md §2).
#include "zsweep.h"

#include <algorithm>
#include <cmath>

#include "../common/cell_topology.h"
#include "../common/predicates.h"

namespace umvr {

using zsweep::SweepFace;

void ZSweepRenderer::prepare(const Mesh& mesh, CountingResource& memory) {
  mesh_ = &mesh;
  frame_.reset();
  faces_ = std::make_unique<zsweep::FaceTable>(memory);
  faces_->build(mesh, memory);
  frame_ = std::make_unique<Frame>(memory);
  // The scratch is alive with the face list, and freed before the use sets are built.
  peakTotalBytes_ = faces_->faceBytes() + std::max(faces_->scratchPeakBytes(), faces_->useSetBytes());
}

void ZSweepRenderer::sortVertices() {
  const auto& vv = frame_->viewVertices;
  auto& order = frame_->sweepOrder;
  order.clear();
  order.reserve(vv.size());
  // Vertices that no face uses never start or end anything.
  for (std::uint32_t v = 0; v < vv.size(); ++v)
    if (faces_->useBegin(v) != faces_->useEnd(v)) order.push_back({vv[v].z, v});
  std::sort(order.begin(), order.end(),
            [](const SweepKey& a, const SweepKey& b) { return a.z < b.z || (a.z == b.z && a.vertex < b.vertex); });
}

double ZSweepRenderer::farthestNeighbourDepth(std::uint32_t vertex) const {
  // The neighbours of a vertex are the other vertices of its faces.
  const auto& vv = frame_->viewVertices;
  const auto& faces = faces_->faces();
  double z = vv[vertex].z;
  for (const std::uint32_t* f = faces_->useBegin(vertex); f != faces_->useEnd(vertex); ++f)
    for (std::uint32_t v : faces[*f].v) z = std::max(z, vv[v].z);
  return z;
}

void ZSweepRenderer::projectFace(std::uint32_t face, int width, int height, FrameStats& stats) {
  const SweepFace& f = faces_->faces()[face];
  const auto& vv = frame_->viewVertices;
  const ViewPoint<double>& a = vv[f.v[0]];
  const ViewPoint<double>& b = vv[f.v[1]];
  const ViewPoint<double>& c = vv[f.v[2]];
  const P2 pa{a.u, a.v}, pb{b.u, b.v}, pc{c.u, c.v};
  PixelRange r;
  if (!pixelRange(std::min({a.u, b.u, c.u}), std::max({a.u, b.u, c.u}), std::min({a.v, b.v, c.v}),
                  std::max({a.v, b.v, c.v}), width, height, r))
    return;
  // A face seen edge-on covers no pixel centre (triangleHit would say 0 everywhere).
  const int area = orient2dSign(pa, pb, pc);
  if (area == 0) return;
  const std::vector<double>& s = mesh_->scalars;
  const double sa = s[f.v[0]], sb = s[f.v[1]], sc = s[f.v[2]];
  const FaceParams<double> fp = makeFaceParams(a, b, c, sa, sb, sc);
  const double zLo = std::min({a.z, b.z, c.z}), zHi = std::max({a.z, b.z, c.z});
  const double sLo = std::min({sa, sb, sc}), sHi = std::max({sa, sb, sc});
  const bool boundary = f.flags & zsweep::kFaceBoundary;
  const int orientation = (f.flags & zsweep::kFaceFlipped) ? -1 : 1;
  // Seen counter-clockwise, the ray leaves the Even side's cell and enters the Odd side's.
  const bool even = f.flags & zsweep::kFaceSolidEven, odd = f.flags & zsweep::kFaceSolidOdd;
  const std::uint16_t rolesSeenCcw = std::uint16_t((even ? zsweep::kUnitEnds : 0) | (odd ? zsweep::kUnitStarts : 0));
  const std::uint16_t rolesSeenCw = std::uint16_t((odd ? zsweep::kUnitEnds : 0) | (even ? zsweep::kUnitStarts : 0));
  ++stats.facesCreated;
  zsweep::PixelLists& pixels = frame_->pixels;
  for (int j = r.j0; j <= r.j1; ++j) {
    for (int i = r.i0; i <= r.i1; ++i) {
      const P2 p = Camera::pixelCenter(i, j);
      const int hit = triangleHitOriented(f.v[0], pa, f.v[1], pb, f.v[2], pc, area, p, stats.degenerateEvents);
      if (!hit) continue;
      // An outward boundary triangle seen clockwise (-1) is a front face: the ray enters.
      const std::int16_t kind = boundary ? (hit * orientation < 0 ? 1 : -1) : 0;
      const std::uint16_t role = hit > 0 ? rolesSeenCcw : rolesSeenCw;
      const double depth = std::clamp(fp.depthAt(p), zLo, zHi);
      const double scalar = std::clamp(fp.scalarAt(p), sLo, sHi);
      pixels.insert(std::uint32_t(j) * std::uint32_t(width) + std::uint32_t(i), depth, scalar, kind, role);
    }
  }
}

void ZSweepRenderer::render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) {
  const Camera camera(view);
  const int width = view.imageWidth, height = view.imageHeight;
  Frame& fr = *frame_;
  projectVertices<double>(camera, *mesh_, fr.viewVertices);
  sortVertices();
  fr.faceProjected.assign(faces_->faces().size(), 0);
  fr.pixels.begin(std::size_t(width) * std::size_t(height));
  float* rgba = width > 0 && height > 0 ? image.pixel(0, 0) : nullptr;

  const auto& order = fr.sweepOrder;
  std::uint64_t flushes = 0;
  double targetZ = order.empty() ? 0.0 : farthestNeighbourDepth(order.front().vertex);
  double lastFlushZ = -INFINITY;
  for (const SweepKey& key : order) {
    // Composite up to the sweep plane before projecting anything that lies on or behind it.
    bool flushNow = false;
    if (flush_ == ZSweepFlush::Target) flushNow = key.z > targetZ;
    else if (flush_ == ZSweepFlush::EveryVertex) flushNow = key.z > lastFlushZ;
    if (flushNow) {
      if (fr.pixels.flush(key.z, integrator, rgba, stats)) ++flushes;
      lastFlushZ = key.z;
      if (flush_ == ZSweepFlush::Target) targetZ = farthestNeighbourDepth(key.vertex);
    }
    for (const std::uint32_t* f = faces_->useBegin(key.vertex); f != faces_->useEnd(key.vertex); ++f) {
      if (fr.faceProjected[*f]) continue;
      fr.faceProjected[*f] = 1;
      projectFace(*f, width, height, stats);
    }
  }
  if (fr.pixels.flush(INFINITY, integrator, rgba, stats)) ++flushes;

  stats.rays += fr.pixels.touchedPixels();
  stats.nanPixels = image.nanPixels();
  stats.extra["unitsInserted"] += double(fr.pixels.unitsInserted());
  stats.extra["maxPixelList"] = std::max(stats.extra["maxPixelList"], double(fr.pixels.maxLength()));
  stats.extra["flushes"] += double(flushes);
  stats.extra["peakPixelListBytes"] =
      std::max(stats.extra["peakPixelListBytes"], double(fr.pixels.peakListBytes()));

  const std::uint64_t frameBytes = capacityBytes(fr.viewVertices) + capacityBytes(fr.sweepOrder) +
                                   capacityBytes(fr.faceProjected) + fr.pixels.listBytes();
  peakTotalBytes_ = std::max(peakTotalBytes_, faces_->faceBytes() + faces_->useSetBytes() + frameBytes);
}

MemoryReport ZSweepRenderer::memory() const {
  MemoryReport r;
  if (!faces_) return r;
  auto add = [&](const char* name, Lifetime lifetime, std::uint64_t bytes) {
    r.entries.push_back({name, lifetime, bytes, bytes});
  };
  add("faces", Lifetime::Persistent, faces_->faceBytes());
  add("faceUseSets", Lifetime::Persistent, faces_->useSetBytes());
  // Freed before prepare returns: held now 0, its size is the peak.
  r.entries.push_back({"faceBuildScratch", Lifetime::Persistent, 0, faces_->scratchPeakBytes()});
  const Frame& fr = *frame_;
  add("viewVertices", Lifetime::PerFrame, capacityBytes(fr.viewVertices));
  add("sweepOrder", Lifetime::PerFrame, capacityBytes(fr.sweepOrder));
  add("faceProjected", Lifetime::PerFrame, capacityBytes(fr.faceProjected));
  add("pixelLists", Lifetime::PerFrame, fr.pixels.listBytes());
  r.peakTotalBytes = peakTotalBytes_;
  return r;
}

std::unique_ptr<Renderer> makeZSweep(Options& options) {
  const std::string flush = options.take("flush", "target", {"target", "vertex", "end"});
  const ZSweepFlush policy =
      flush == "vertex" ? ZSweepFlush::EveryVertex : (flush == "end" ? ZSweepFlush::End : ZSweepFlush::Target);
  return std::make_unique<ZSweepRenderer>(policy);
}

}  // namespace umvr
