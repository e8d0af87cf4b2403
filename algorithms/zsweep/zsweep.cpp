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
//   starRows         per frame   with bands only (suite): 8 B/vertex, the rows its faces reach
//   pixelLists       per frame   16 B/pixel list header + 4 B/pixel dirty list + the unit
//                                pool: blocks of up to 6 units (128 B, two cache lines) + 4 B
//                                free-stack slot, in chunks of 8192 blocks; a pixel's units
//                                are a chain of blocks; emptied blocks are recycled
//   (the segments are composited into the frame buffer, the image, as in the paper: no
//   colour store per pixel of its own)
//
// Deviations from the paper (README.md explains each):
//  - Coverage is decided by the suite's exact, symbolically perturbed predicate
//    (triangleHit) at pixel centres, as in every ray caster here, instead of a scan
//    converter's fill rule; so a pixel ray's units are exactly its cell crossings. The
//    shared TriangleCoverage scans a face row by row and makes the same decisions.
//  - Unit depths and scalars are clamped to their face's vertex range, which keeps a unit
//    of a not yet projected face from landing in front of the sweep plane.
//  - Empty space is decided by a count of boundary entries minus exits, not by the flag of
//    one unit, so that units at equal depth (rays through vertices and edges) may come in
//    any order without opening or closing a segment wrongly.
//  - Flushing visits a dirty list of the pixels with pending units instead of rescanning
//    the screen region the projected faces covered.
//  - A pixel's units are kept in blocks of six (a linked list of small arrays) instead of
//    one list entry each, and insertions wait in a short queue that fetches their lists
//    ahead: the same lists in the same order, read a cache line at a time.
//  - Orthographic views only, double precision; faces are triangles (a hex quad split along
//    the diagonal through its smallest vertex id, ARCHITECTURE.md §2).
//  - Bands and threads (not in the paper): bands=N, bandPixels=N or --threads N cut the image
//    into bands of rows; each band sweeps every vertex in the shared order and projects only
//    into its own pixels, with its own pixel lists (README.md, Bands and threads). The
//    default on one thread is one band: the paper's sweep.
#include "zsweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "../common/cell_topology.h"
#include "../common/coverage.h"
#include "../common/error.h"
#include "../common/parallel.h"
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

// The rows each vertex's faces can cover: the union of pixelRange's rows over its faces.
void ZSweepRenderer::findStarRows(int height) {
  const auto& vv = frame_->viewVertices;
  auto& rows = frame_->starRows;
  rows.assign(vv.size(), RowSpan{INT32_MAX, INT32_MIN});
  for (const SweepFace& f : faces_->faces()) {
    const double vLo = std::min({vv[f.v[0]].v, vv[f.v[1]].v, vv[f.v[2]].v});
    const double vHi = std::max({vv[f.v[0]].v, vv[f.v[1]].v, vv[f.v[2]].v});
    // As pixelRange (its guard included), clamped to one row outside the image.
    const std::int32_t j0 = clampedFloor(vLo - 0.5, -1, height), j1 = clampedCeil(vHi - 0.5, -1, height);
    for (const std::uint32_t v : f.v) rows[v].j0 = std::min(rows[v].j0, j0), rows[v].j1 = std::max(rows[v].j1, j1);
  }
}

// Whether the sweep meets `face` first at `vertex`: the face's smallest vertex in the sweep
// order (depth, then id). A tile's sweep projects a face there instead of keeping a
// projected flag per face and tile.
bool ZSweepRenderer::firstInSweep(std::uint32_t vertex, std::uint32_t face) const {
  const auto& vv = frame_->viewVertices;
  for (const std::uint32_t v : faces_->faces()[face].v)
    if (vv[v].z < vv[vertex].z || (vv[v].z == vv[vertex].z && v < vertex)) return false;
  return true;
}

// Project one face into the lists of the pixels of `tile` it covers (pixels indexed within
// the tile, row-major).
void ZSweepRenderer::projectFace(std::uint32_t face, const PixelRange& tile, int width, int height,
                                 zsweep::PixelLists& pixels, FrameStats& stats) {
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
  r.i0 = std::max(r.i0, tile.i0), r.i1 = std::min(r.i1, tile.i1);
  r.j0 = std::max(r.j0, tile.j0), r.j1 = std::min(r.j1, tile.j1);
  if (r.i0 > r.i1 || r.j0 > r.j1) return;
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
  const std::uint8_t rolesSeenCcw = std::uint8_t((even ? zsweep::kUnitEnds : 0) | (odd ? zsweep::kUnitStarts : 0));
  const std::uint8_t rolesSeenCw = std::uint8_t((odd ? zsweep::kUnitEnds : 0) | (even ? zsweep::kUnitStarts : 0));
  ++stats.facesCreated;
  const std::uint32_t stride = std::uint32_t(tile.i1 - tile.i0 + 1);
  // Every covered pixel centre is hit with the face's orientation (the shared coverage makes
  // triangleHitOriented's decisions, testing only the pixels next to an edge). An outward
  // boundary triangle seen clockwise (-1) is a front face: the ray enters.
  const int kind = boundary ? (area * orientation < 0 ? 1 : -1) : 0;
  const std::uint8_t role = area > 0 ? rolesSeenCcw : rolesSeenCw;
  const TriangleCoverage coverage(f.v[0], pa, f.v[1], pb, f.v[2], pc, area);
  coverage.forEach(r, stats.degenerateEvents, [&](int i, int j) {
    const P2 p = Camera::pixelCenter(i, j);
    const double depth = std::clamp(fp.depthAt(p), zLo, zHi);
    const double scalar = std::clamp(fp.scalarAt(p), sLo, sHi);
    pixels.insert(std::uint32_t(j - tile.j0) * stride + std::uint32_t(i - tile.i0), depth, scalar, kind, role);
  });
}

// Sweep every vertex for the pixels of one tile. `alone`: the tile is the whole image and
// faceProjected marks the projected faces (the paper's way); otherwise firstInSweep decides.
void ZSweepRenderer::sweepTile(const PixelRange& tile, std::size_t tilePixels, bool alone, const Integrator& integrator,
                               zsweep::PixelLists& pixels, Image& image, SweepCounters& counters, FrameStats& stats) {
  Frame& fr = *frame_;
  const int width = image.width(), height = image.height();
  pixels.begin(tilePixels);
  // The band's pixels are contiguous rows of the frame buffer, indexed as in the lists.
  float* rgba = tilePixels > 0 ? image.pixel(tile.i0, tile.j0) : nullptr;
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
      if (pixels.flush(key.z, integrator, rgba, stats)) ++flushes;
      lastFlushZ = key.z;
      if (flush_ == ZSweepFlush::Target) targetZ = farthestNeighbourDepth(key.vertex);
    }
    if (!alone && (fr.starRows[key.vertex].j1 < tile.j0 || fr.starRows[key.vertex].j0 > tile.j1)) continue;
    for (const std::uint32_t* f = faces_->useBegin(key.vertex); f != faces_->useEnd(key.vertex); ++f) {
      if (alone) {
        if (fr.faceProjected[*f]) continue;
        fr.faceProjected[*f] = 1;
      } else if (!firstInSweep(key.vertex, *f)) {
        continue;
      }
      projectFace(*f, tile, width, height, pixels, stats);
    }
  }
  if (pixels.flush(INFINITY, integrator, rgba, stats)) ++flushes;

  counters.flushes = std::max(counters.flushes, flushes);
  counters.touched += pixels.touchedPixels();
  counters.units += pixels.unitsInserted();
  counters.maxLength = std::max(counters.maxLength, pixels.maxLength());
  counters.peakListBytes = std::max(counters.peakListBytes, pixels.peakListBytes());
}

void ZSweepRenderer::render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) {
  const Camera camera(view);
  const int width = view.imageWidth, height = view.imageHeight;
  Frame& fr = *frame_;
  projectVertices<double>(camera, *mesh_, fr.viewVertices);
  sortVertices();
  // Bands of whole rows, swept one after the other on one thread (bands=N, or bandPixels=N:
  // as many rows as N pixels fill, so that a band's lists stay near the core at every image
  // size) or handed to threads, a few per thread for balance: each band sweeps every vertex in
  // the shared order and projects only into its own pixels, so a pixel's units, flushes and
  // colour are the same whatever the band.
  const int bands = bands_ > 0 ? bands_ : (cutThreads() > 1 ? 4 * cutThreads() : 1);
  const int bandHeight = bandPixels_ > 0 ? std::clamp(bandPixels_ / width, 1, height) : (height + bands - 1) / bands;
  const TileGrid grid =
      bandHeight < height ? TileGrid(width, height, width, bandHeight) : TileGrid::whole(width, height);
  const int threadCount = threadsFor(share().count(grid.count()), threads());
  const bool alone = grid.count() == 1;
  if (alone) fr.faceProjected.assign(faces_->faces().size(), 0);
  else findStarRows(height);
  while (int(fr.pixels.size()) < threadCount) fr.pixels.push_back(std::make_unique<zsweep::PixelLists>(fr.memory));
  // Every band's lists are sized for a full band (the last may be shorter), so a thread's
  // lists are allocated once per frame size.
  const std::size_t tilePixels = std::size_t(grid.tileWidth()) * std::size_t(grid.tileHeight());
  PerThread<SweepCounters> counters(threadCount);
  PerThread<FrameStats> perThread(threadCount);
  stats.threads = parallelTiles(grid, share(), threadCount, [&](const PixelRange& tile, int t) {
    const std::size_t k = std::size_t(t);
    sweepTile(tile, tilePixels, alone, integrator, *fr.pixels[k], image, counters[k], perThread[k]);
  });
  SweepCounters all;
  std::uint64_t laneBytes = 0;
  for (int t = 0; t < threadCount; ++t) {
    const SweepCounters& c = counters[std::size_t(t)];
    stats.add(perThread[std::size_t(t)]);
    all.flushes = std::max(all.flushes, c.flushes);
    all.touched += c.touched, all.units += c.units, all.peakListBytes += c.peakListBytes;
    all.maxLength = std::max(all.maxLength, c.maxLength);
    laneBytes += fr.pixels[std::size_t(t)]->listBytes();
  }
  stats.rays += all.touched;
  stats.nanPixels = image.nanPixels();
  stats.extra["unitsInserted"] += double(all.units);
  stats.extra["maxPixelList"] = std::max(stats.extra["maxPixelList"], double(all.maxLength));
  stats.extra["flushes"] += double(all.flushes);
  stats.extra["peakPixelListBytes"] = std::max(stats.extra["peakPixelListBytes"], double(all.peakListBytes));
  stats.extra["bands"] = double(grid.count());

  const std::uint64_t frameBytes =
      capacityBytes(fr.viewVertices) + capacityBytes(fr.sweepOrder) + capacityBytes(fr.faceProjected) +
      capacityBytes(fr.starRows) + laneBytes;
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
  add("starRows", Lifetime::PerFrame, capacityBytes(fr.starRows));
  // Per-thread lists: one entry, with the bytes of every thread's.
  std::uint64_t listBytes = 0;
  for (const auto& lists : fr.pixels) listBytes += lists->listBytes();
  add("pixelLists", Lifetime::PerFrame, listBytes);
  r.peakTotalBytes = peakTotalBytes_;
  return r;
}

std::unique_ptr<Renderer> makeZSweep(Options& options) {
  const std::string flush = options.take("flush", "target", {"target", "vertex", "end"});
  const ZSweepFlush policy =
      flush == "vertex" ? ZSweepFlush::EveryVertex : (flush == "end" ? ZSweepFlush::End : ZSweepFlush::Target);
  const int bands = int(options.takeInt("bands", 0, 0, 4096));
  const int bandPixels = int(options.takeInt("bandPixels", 0, 0, 1 << 28));
  if (bands > 0 && bandPixels > 0)
    throw InputError("--option bands=" + std::to_string(bands) + " and --option bandPixels=" +
                     std::to_string(bandPixels) + ": give one of them (bands fixes the count, bandPixels the size)");
  return std::make_unique<ZSweepRenderer>(policy, bands, bandPixels);
}

}  // namespace umvr
