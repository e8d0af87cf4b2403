// Per-pixel lists of entry faces sorted by depth (Pina et al. 2007, after Bunyk et al. 1997),
// rebuilt every frame by projecting the visible boundary faces:
//
//   pixelEntryOffsets  uint32 per pixel + 1                  4 B/pixel
//   pixelEntries       {depth double, cell·F + face uint32}  16 B per (pixel, entry face)
//
// A boundary triangle is visible when it is front-facing (clockwise in view space); pixel
// (i, j) gets an entry when triangleHit at its centre is -1, the same perturbed fill rule the
// walk and the reference use, so an entry exists exactly where the ray enters the mesh (the
// shared TriangleCoverage makes those decisions, testing only the pixels next to an edge). Two
// passes over the visible faces (count, then fill) keep the lists in one contiguous array
// without a temporary; the face's parameters are asked of the face store once per face, when
// its first pixel is found, and give each entry's depth.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory_resource>

#include "../common/coverage.h"
#include "../common/predicates.h"
#include "../common/stats.h"
#include "../common/view.h"
#include "cell_adjacency.h"
#include "discard_resize.h"
#include "face_context.h"

namespace umvr {

struct PixelEntry {
  double depth;
  std::uint32_t cellFace;  // cell · F + local triangle
  std::uint32_t unused;
};

struct EntryLists {
  explicit EntryLists(CountingResource& memory)
      : offsets(memory.named("pixelEntryOffsets")), entries(memory.named("pixelEntries")) {}
  std::pmr::vector<std::uint32_t> offsets;
  std::pmr::vector<PixelEntry> entries;
  std::uint64_t maxPerPixel = 0;
  std::uint64_t bytes() const { return capacityBytes(offsets) + capacityBytes(entries); }
};

namespace entry_detail {

// Call f(cellFace, tri, a, b, c, range) for every front-facing boundary triangle whose
// projection may hold a pixel centre.
template <int kFaces, class F>
void forVisibleBoundaryFaces(const Mesh& mesh, const std::uint32_t* neighbours, const ViewPoint<double>* vv,
                             int width, int height, F&& f) {
  const std::size_t cellCount = mesh.cellCount();
  for (std::uint32_t c = 0; c < cellCount; ++c) {
    const std::uint32_t* nb = neighbours + std::size_t(c) * kFaces;
    bool any = false;
    for (int k = 0; k < kFaces; ++k) any |= nb[k] == CellAdjacency::kNoCell;
    if (!any) continue;
    Tri tris[12];
    cellTriangles(mesh, c, tris);
    for (int k = 0; k < kFaces; ++k) {
      if (nb[k] != CellAdjacency::kNoCell) continue;
      const Tri& t = tris[k];
      const P2 a{vv[t[0]].u, vv[t[0]].v}, b{vv[t[1]].u, vv[t[1]].v}, cc{vv[t[2]].u, vv[t[2]].v};
      if (orient2dSign(a, b, cc) != -1) continue;
      PixelRange r;
      if (!pixelRange(std::min({a.u, b.u, cc.u}), std::max({a.u, b.u, cc.u}), std::min({a.v, b.v, cc.v}),
                      std::max({a.v, b.v, cc.v}), width, height, r))
        continue;
      f(c * std::uint32_t(kFaces) + std::uint32_t(k), t, a, b, cc, r);
    }
  }
}

}  // namespace entry_detail

// Build `lists` for this frame. `store.params(cellFace, kNoCell, tri, stats)` gives a face's
// parameters (ME-Ray: created in the store; EME-Ray: computed).
template <int kFaces, class Store>
void buildEntryLists(const Mesh& mesh, const std::uint32_t* neighbours, const ViewPoint<double>* vv, int width,
                     int height, EntryLists& lists, Store& store, FrameStats& stats) {
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  auto& off = lists.offsets;
  resizeDiscarding(off, pixels + 1);
  std::fill(off.begin(), off.end(), 0u);
  // Count the entries of every pixel (degenerate events are counted in the fill pass only).
  std::uint64_t uncounted = 0;
  entry_detail::forVisibleBoundaryFaces<kFaces>(
      mesh, neighbours, vv, width, height, [&](std::uint32_t, const Tri& t, P2 a, P2 b, P2 c, const PixelRange& r) {
        TriangleCoverage(t[0], a, t[1], b, t[2], c, -1).forEach(r, uncounted, [&](int i, int j) {
          ++off[std::size_t(j) * width + i + 1];
        });
      });
  for (std::size_t p = 0; p < pixels; ++p) off[p + 1] += off[p];
  resizeDiscarding(lists.entries, off[pixels]);
  // Fill, using off[p] as pixel p's cursor; afterwards off[p] is p's end, shifted back below.
  PixelEntry* entries = lists.entries.data();
  entry_detail::forVisibleBoundaryFaces<kFaces>(
      mesh, neighbours, vv, width, height, [&](std::uint32_t cf, const Tri& t, P2 a, P2 b, P2 c, const PixelRange& r) {
        FaceParams<double> fp{};
        bool created = false;
        TriangleCoverage(t[0], a, t[1], b, t[2], c, -1).forEach(r, stats.degenerateEvents, [&](int i, int j) {
          if (!created) fp = store.params(cf, CellAdjacency::kNoCell, t, stats), created = true;
          entries[off[std::size_t(j) * width + i]++] = {fp.depthAt(Camera::pixelCenter(i, j)), cf, 0};
        });
      });
  for (std::size_t p = pixels; p > 0; --p) off[p] = off[p - 1];
  off[0] = 0;
  // Sort every pixel's entries front to back (ties by face, so the order is deterministic).
  std::uint64_t maxPerPixel = 0;
  auto before = [](const PixelEntry& x, const PixelEntry& y) {
    return x.depth < y.depth || (x.depth == y.depth && x.cellFace < y.cellFace);
  };
  for (std::size_t p = 0; p < pixels; ++p) {
    PixelEntry* b = entries + off[p];
    PixelEntry* e = entries + off[p + 1];
    maxPerPixel = std::max<std::uint64_t>(maxPerPixel, std::uint64_t(e - b));
    if (e - b > 16) {
      std::sort(b, e, before);
      continue;
    }
    for (PixelEntry* x = b + 1; x < e; ++x)
      for (PixelEntry* y = x; y > b && before(*y, *(y - 1)); --y) std::swap(*y, *(y - 1));
  }
  lists.maxPerPixel = maxPerPixel;
}

}  // namespace umvr
