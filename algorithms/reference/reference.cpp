// reference: brute-force ray/cell clipping, the oracle every algorithm is tested against.
//
// Structures (all per frame, through the CountingResource):
//   viewUV      double (u, v) of every vertex            16 B/vertex
//   viewDepth   long double depth of every vertex        16 B/vertex
//   binStart    offsets of the 16×16-pixel bin grid      4 B/bin
//   binCells    cells listed in every bin their projected box overlaps
//
// Method: for pixel centre p, every cell in p's bin whose projected box holds p is clipped:
// each of its outward triangles is tested with the shared perturbed predicate
// (triangleHit); front hits are entries, back hits exits, depth and scalar interpolated with
// long double barycentric weights. A cell's hits sorted by depth give its segments (a
// non-planar hex may give two). All segments of the ray, sorted by entry, go to the
// integrator. No connectivity, so nothing can be lost between cells.
#include "reference.h"

#include <algorithm>
#include <cmath>

#include "../common/cell_topology.h"
#include "../common/parallel.h"

namespace umvr {
namespace {
constexpr int kBin = 16;  // pixels per bin side
}

void ReferenceRenderer::prepare(const Mesh& mesh, CountingResource& memory) {
  mesh_ = &mesh;
  memory_ = &memory;
  frame_ = std::make_unique<Frame>(memory);
}

void ReferenceRenderer::beginFrame(const View& view) {
  auto& uv_ = frame_->uv;
  auto& depth_ = frame_->depth;
  auto& binStart_ = frame_->binStart;
  auto& binCells_ = frame_->binCells;
  const Camera cam(view);
  const Mesh& m = *mesh_;
  width_ = view.imageWidth;
  height_ = view.imageHeight;
  uv_.resize(m.points.size());
  depth_.resize(m.points.size());
  const Vec3 dir = cam.dir();
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Vec3 q = cam.project(m.points[v]);
    uv_[v] = {q.x, q.y};
    const Vec3 d = m.points[v] - view.center;
    depth_[v] = (long double)d.x * dir.x + (long double)d.y * dir.y + (long double)d.z * dir.z;
  }
  binsX_ = (width_ + kBin - 1) / kBin;
  binsY_ = (height_ + kBin - 1) / kBin;
  const std::size_t bins = std::size_t(binsX_) * binsY_;
  binStart_.assign(bins + 1, 0);
  // Two passes over the cells: count per bin, then fill.
  auto forBins = [&](std::size_t c, auto&& f) {
    const std::uint32_t* v = m.cell(c);
    double uLo = INFINITY, uHi = -INFINITY, vLo = INFINITY, vHi = -INFINITY;
    for (int k = 0; k < m.stride(); ++k) {
      uLo = std::min(uLo, uv_[v[k]].u), uHi = std::max(uHi, uv_[v[k]].u);
      vLo = std::min(vLo, uv_[v[k]].v), vHi = std::max(vHi, uv_[v[k]].v);
    }
    PixelRange r;
    if (!pixelRange(uLo, uHi, vLo, vHi, width_, height_, r)) return;
    for (int by = r.j0 / kBin; by <= r.j1 / kBin; ++by)
      for (int bx = r.i0 / kBin; bx <= r.i1 / kBin; ++bx) f(std::size_t(by) * binsX_ + bx);
  };
  for (std::size_t c = 0; c < m.cellCount(); ++c) forBins(c, [&](std::size_t b) { ++binStart_[b + 1]; });
  for (std::size_t b = 0; b < bins; ++b) binStart_[b + 1] += binStart_[b];
  binCells_.resize(binStart_[bins]);
  std::pmr::vector<std::uint32_t> fill(binStart_.begin(), binStart_.end() - 1, memory_->named("binFill"));
  for (std::size_t c = 0; c < m.cellCount(); ++c)
    forBins(c, [&](std::size_t b) { binCells_[fill[b]++] = std::uint32_t(c); });
  peakFrameBytes_ = std::max<std::uint64_t>(peakFrameBytes_, memory_->currentBytes());
}

void ReferenceRenderer::clipCell(std::uint32_t c, P2 p, std::vector<Segment>& out, FrameStats& stats) const {
  const Mesh& m = *mesh_;
  const auto& uv_ = frame_->uv;
  const auto& depth_ = frame_->depth;
  Tri tris[12];
  const int n = cellTriangles(m, c, tris);
  struct Hit {
    long double z;
    double s;
    int side;  // -1 entry (front face), +1 exit (back face)
  };
  Hit hits[12];
  int nh = 0;
  for (int t = 0; t < n; ++t) {
    const Tri& tr = tris[t];
    const P2 a = uv_[tr[0]], b = uv_[tr[1]], cc = uv_[tr[2]];
    const int side = triangleHit(tr[0], a, tr[1], b, tr[2], cc, p, stats.degenerateEvents);
    if (!side) continue;
    // Barycentric weights from long double edge functions of the exact double inputs.
    auto edge = [](P2 x, P2 y, P2 q) {
      return ((long double)y.u - x.u) * ((long double)q.v - x.v) - ((long double)y.v - x.v) * ((long double)q.u - x.u);
    };
    const long double wa = edge(b, cc, p), wb = edge(cc, a, p), wc = edge(a, b, p);
    const long double sum = wa + wb + wc;
    long double la = wa / sum, lb = wb / sum, lc = wc / sum;
    // The perturbed point may sit exactly on an edge: clamp the weights to the triangle.
    la = std::max(la, 0.0L), lb = std::max(lb, 0.0L), lc = std::max(lc, 0.0L);
    const long double norm = la + lb + lc;
    la /= norm, lb /= norm, lc /= norm;
    hits[nh++] = {la * depth_[tr[0]] + lb * depth_[tr[1]] + lc * depth_[tr[2]],
                  double(la * m.scalars[tr[0]] + lb * m.scalars[tr[1]] + lc * m.scalars[tr[2]]), side};
  }
  if (nh < 2) return;
  // Insertion sort by depth, entries first on ties (at most 12 hits).
  for (int k = 1; k < nh; ++k)
    for (int m = k; m > 0 && (hits[m].z < hits[m - 1].z || (hits[m].z == hits[m - 1].z && hits[m].side < hits[m - 1].side)); --m)
      std::swap(hits[m], hits[m - 1]);
  // Pair each entry with the next exit.
  for (int k = 0; k + 1 < nh; ++k) {
    if (hits[k].side != -1) continue;
    int e = k + 1;
    while (e < nh && hits[e].side != 1) ++e;
    if (e == nh) break;
    out.push_back({hits[k].z, hits[e].z, hits[k].s, hits[e].s});
    k = e;
  }
}

Rgba ReferenceRenderer::tracePixel(const Integrator& integ, int i, int j, FrameStats& stats) const {
  thread_local std::vector<Segment> segs;
  segs.clear();
  const P2 p = Camera::pixelCenter(i, j);
  const std::size_t bin = std::size_t(j / kBin) * binsX_ + i / kBin;
  const Mesh& m = *mesh_;
  const auto& uv_ = frame_->uv;
  const auto& binStart_ = frame_->binStart;
  const auto& binCells_ = frame_->binCells;
  for (std::uint32_t k = binStart_[bin]; k < binStart_[bin + 1]; ++k) {
    const std::uint32_t c = binCells_[k];
    const std::uint32_t* v = m.cell(c);
    double uLo = INFINITY, uHi = -INFINITY, vLo = INFINITY, vHi = -INFINITY;
    for (int q = 0; q < m.stride(); ++q) {
      uLo = std::min(uLo, uv_[v[q]].u), uHi = std::max(uHi, uv_[v[q]].u);
      vLo = std::min(vLo, uv_[v[q]].v), vHi = std::max(vHi, uv_[v[q]].v);
    }
    if (p.u < uLo || p.u > uHi || p.v < vLo || p.v > vHi) continue;
    clipCell(c, p, segs, stats);
  }
  Rgba px;
  if (segs.empty()) return px;
  ++stats.rays;
  std::sort(segs.begin(), segs.end(), [](const Segment& x, const Segment& y) { return x.zIn < y.zIn; });
  for (const Segment& s : segs) {
    ++stats.segments;
    ++stats.cellSteps;
    integ.segment(double(s.zOut - s.zIn), s.sIn, s.sOut, px);
    if (integ.done(px)) break;
  }
  return px;
}

void ReferenceRenderer::render(const View& view, const Integrator& integ, Image& image, FrameStats& stats) {
  beginFrame(view);
  PerThread<FrameStats> perThread(threads());
  stats.threads = parallelFor(height_, share(), threads(), [&](int j, int t) {
    for (int i = 0; i < width_; ++i) image.set(i, j, tracePixel(integ, i, j, perThread[std::size_t(t)]));
  });
  for (std::size_t t = 0; t < perThread.size(); ++t) stats.add(perThread[t]);
  stats.nanPixels = image.nanPixels();
}

MemoryReport ReferenceRenderer::memory() const {
  MemoryReport r;
  if (!frame_) return r;
  const auto& uv_ = frame_->uv;
  const auto& depth_ = frame_->depth;
  const auto& binStart_ = frame_->binStart;
  const auto& binCells_ = frame_->binCells;
  r.entries = {{"viewUV", Lifetime::PerFrame, capacityBytes(uv_), capacityBytes(uv_)},
               {"viewDepth", Lifetime::PerFrame, capacityBytes(depth_), capacityBytes(depth_)},
               {"binStart", Lifetime::PerFrame, capacityBytes(binStart_), capacityBytes(binStart_)},
               {"binCells", Lifetime::PerFrame, capacityBytes(binCells_), capacityBytes(binCells_)}};
  r.peakTotalBytes = peakFrameBytes_;
  return r;
}

std::unique_ptr<Renderer> makeReference(Options&) { return std::make_unique<ReferenceRenderer>(); }

}  // namespace umvr
