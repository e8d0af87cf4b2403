// VF-Ray: Visible Faces Ray-Casting.
//   P. Ribeiro, A. Maximo, C. Bentes, A. Oliveira, R. Farias. "Memory-Aware and Efficient
//   Ray-Casting Algorithm". SIBGRAPI 2007 (XX Brazilian Symposium on Computer Graphics and
//   Image Processing), pp. 147–154.
//
// The rays of one visible (front-facing boundary) face are coherent: they cross almost the
// same cells, so the faces they cross are computed once per visible face, kept in
// computedFaces, and dropped when the next visible face starts. Memory per frame stays
// bounded by the largest such set instead of growing with every face of the mesh.
//
// Structures (allocated through the CountingResource under these names; bytes for the
// double build, float build in brackets; F = 4 faces per tet, 12 triangles per hex):
//   persistent (prepare)
//     useSetOffsets   Use_Set offsets                         4 B per vertex
//     useSetCells     Use_Set incident cells                  4 B per cell corner (16 B/tet)
//     faceSlots       per cell face: index into computedFaces 4 B per face slot (16 B/tet)
//     boundaryFaces   (cell, local face) of every boundary    4 B per boundary triangle
//                     triangle, found once through the Use_Sets (view independent)
//     neighbours      only with --option neighbours=1: the    4 B per face slot (16 B/tet)
//                     cell across each face
//   per frame (render)
//     viewVertices    view-space (u, v, z) of every vertex    24 B [12 B] per vertex
//     visibleFaces    front-facing boundary triangles with    16 B [12 B] per boundary triangle
//                     their nearest-vertex depth and screen
//                     key, sorted
//     pixelPieces     the pieces of the pixels entered more   48 B [40 B] per piece; empty on
//                     than once (re-entry), kept until they   a convex mesh, no cost per pixel
//                     are sorted at the end of the tile
//   statistics (counted apart, not the algorithm's memory)
//     creationCounts  per face slot: times the face was       2 B per face slot (8 B/tet);
//                     created this frame (one per thread)     only for the paper's histogram,
//                                                             in statistics frames only
//   per visible face
//     computedFaces   face planes (depth, scalar) + the cell  56 B [32 B] per face created,
//                     across + owning slot; cleared (size 0)  capacity = the largest set
//                     after every visible face; with --option faceStore=recycle not
//                     emptied: full, it overwrites its oldest record, grown by the same
//                     rule (never more bytes); with --option keepFaces=KIB a ring of that
//                     size kept for the whole frame instead (per frame, not grown)
// The mesh (points, scalars, cells) is the harness's input and is not counted here. On the
// Blunt Fin (187,395 tets, 512², double): persistent 6.2 MB = 33.2 B/tet, peak of the sum
// 11.0 MB; per structure in README.md.
//
// Method, per frame: project the vertices; keep the boundary triangles that face the viewer
// (clockwise in view space) and sort them in the screen order of their centroids (or, with
// faceOrder=depth, the paper's, by their nearest vertex depth); for each one, for
// every pixel centre of its projected box that it covers (the shared perturbed predicate,
// the same decision as triangleHit(...) == -1, so every pixel centre inside the boundary's
// silhouette is covered exactly once per entry), walk the ray from the face to the boundary
// exit: in each cell the exit is the back triangle holding the pixel centre, its face
// record is loaded through the cell's slot or created (planes from the face's vertices in
// sortedTri order, so both cells agree; the cell across found in the Use_Sets of the face's
// vertices), the segment goes to the integrator. The walk's result is one piece (colour,
// alpha, entry and exit depth) of the pixel.
//
// Depth order of pieces (non-convex meshes): a pixel may be entered through several visible
// faces. Before any walk, the visible faces' coverage (the casting pass's own decisions, no
// walk) counts each pixel's entries in the image itself (the caller clears it, so no
// structure per pixel is needed). A pixel entered once takes its piece at once; the pieces of
// a pixel entered more than once are stored in pixelPieces and, at the end of the tile,
// sorted by entry depth and composited. So the image is exact in every case, every piece is
// walked once, and the cost (a coverage pass and 48 B per stored piece) is paid only where a
// ray enters the mesh more than once.
//
// Deviations from the paper:
//   - Degenerate rays (through vertices, along edges, in face planes) are not resolved by
//     Pina et al.'s case analysis through the Use_Sets: every inside test is the suite's
//     exact orient2d with a consistent symbolic perturbation (common/predicates.h), under
//     which a ray always meets exactly one entry and one exit triangle of each tet it
//     crosses, so no case analysis is needed and none is lost or counted twice.
//   - A tet's exit is found from the signs of the pixel centre relative to the three edges
//     from the apex (the entry face's edge signs are implied), not by intersecting faces.
//   - The pieces of a re-entered pixel are composited in depth order as above; the paper
//     composites in visible-face order, which is only right when visible faces do not overlap
//     in depth.
//   - So the visible faces need not come in depth order, and by default they are cast in the
//     shared screen order (screen_order.h) of their centroids: consecutive visible faces are
//     then neighbours and their rays find the same cells still in the caches. The same image,
//     faces created and memory as the paper's depth order (faceOrder=depth; tested), less time
//     where a visible face covers few pixels (README.md, "Order of the visible faces").
//   - The boundary triangle list is cached in prepare (found with the Use_Sets: a face is on
//     the boundary when no other cell holds it); the paper does not say how it finds it.
//   - A face slot is valid when the record it indexes names it back (sparse-set check), so
//     clearing computedFaces is O(1) and needs no generation stamp per slot.
//   - Hexahedra: quads split in two triangles (ARCHITECTURE.md §2); the exit is the nearest back
//     triangle at or beyond the entry depth (a non-planar hex may hold two).
//   - Double precision by default (the paper's own code is single precision; see
//     --option precision=float).
//   - Threads (the paper's VF-Ray is sequential; its stated next step is a parallel one):
//     with --threads N the image is cut into screen tiles that own their pixels. Each tile
//     casts, in the one sorted order, the visible faces overlapping it, clipped to its
//     pixels, with the thread's own computedFaces and pixelPieces (a "lane"); faceSlots is
//     shared (a slot another thread overwrote fails the owner check and the face is created
//     again). Handing whole visible faces to threads instead would let two threads write one
//     pixel, and the deferral of re-entered pixels needs one owner per pixel. One thread is
//     the whole image as one tile: the paper's algorithm unchanged.
#include "vfray.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "../common/cell_topology.h"
#include "../common/coverage.h"
#include "../common/error.h"
#include "../common/face_params.h"
#include "../common/parallel.h"
#include "../common/screen_order.h"
#include "../common/use_set.h"
#include "vfray_structures.h"
#include "vfray_walk.h"

namespace umvr {
namespace {

using namespace vfray;

constexpr std::uint32_t kBoundaryMark = kNoSlot - 1;  // prepare's temporary mark in faceSlots
// Alpha of a pixel entered more than once, once its first piece is cast (no piece gives it):
// its pieces wait in pixelPieces for the end of the tile.
constexpr float kReentered = -1.0f;

Rgba over(const Rgba& front, const Rgba& back) {
  const double t = 1.0 - front.a;
  return {front.r + t * back.r, front.g + t * back.g, front.b + t * back.b, front.a + t * back.a};
}

template <class Real>
class VfRay final : public Renderer {
 public:
  VfRay(bool neighbours, StorePolicy store, std::size_t keptFaces, FaceOrder order)
      : useNeighbours_(neighbours), storePolicy_(store), keptFaces_(keptFaces), faceOrder_(order) {}

  std::string_view name() const override { return "vfray"; }
  Capabilities capabilities() const override { return {true, true, true, true}; }
  bool hasStatistics() const override { return true; }
  void prepare(const Mesh& mesh, CountingResource& memory) override;
  void render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) override;
  MemoryReport memory() const override;

 private:
  // Constructed on the CountingResource in prepare() (a pmr container keeps the resource it
  // was built with).
  struct Persistent {
    Persistent(const Mesh& mesh, CountingResource& m, bool neighbours)
        : useSet(mesh, m.named("useSetOffsets"), m.named("useSetCells")),
          faceSlots(m.named("faceSlots")),
          boundaryFaces(m.named("boundaryFaces")),
          neighbours(neighbours ? m.named("neighbours") : std::pmr::get_default_resource()) {}
    UseSet useSet;
    TrackedVector<std::uint32_t> faceSlots, boundaryFaces, neighbours;
  };
  // What each render thread owns: its computedFaces, its store of re-entered pieces, and its
  // creation counts (statistics; private so that counting needs no atomic or shared line).
  struct Lane {
    explicit Lane(CountingResource& m)
        : pixelPieces(m.named("pixelPieces")),
          computedFaces(m.named("computedFaces")),
          creationCounts(m.statistics("creationCounts")) {}
    TrackedVector<StoredPiece<Real>> pixelPieces;
    FaceStore<Real> computedFaces;
    TrackedVector<std::uint16_t> creationCounts;
    std::uint64_t bytes() const { return pixelPieces.bytes() + computedFaces.faces.bytes(); }
    // Bytes held at the lane's worst moment beyond what it holds now (growth transients).
    std::uint64_t transientBytes() const {
      return std::max(pixelPieces.peakBytes - pixelPieces.bytes(),
                      computedFaces.faces.peakBytes - computedFaces.faces.bytes());
    }
  };
  struct Frame {
    explicit Frame(CountingResource& m)
        : memory(m),
          viewVertices(m.named("viewVertices")),
          visibleFaces(m.named("visibleFaces")) {
      lanes.push_back(std::make_unique<Lane>(m));
    }
    CountingResource& memory;
    TrackedVector<ViewPoint<Real>> viewVertices;
    TrackedVector<VisibleFace<Real>> visibleFaces;
    std::vector<std::unique_ptr<Lane>> lanes;  // one per thread that ran
  };

  struct PassCounters {
    std::uint64_t entries = 0;  // (pixel, visible face) pairs walked
    std::uint64_t rays = 0, reenteredPixels = 0, reenteredPieces = 0;
    std::size_t maxComputedFaces = 0;
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;  // box of the re-entered pixels
    void add(const PassCounters& o) {
      entries += o.entries, rays += o.rays, reenteredPixels += o.reenteredPixels, reenteredPieces += o.reenteredPieces;
      maxComputedFaces = std::max(maxComputedFaces, o.maxComputedFaces);
    }
  };
  // Largest side of the screen tiles handed to threads (TileGrid::forThreads): every tile
  // scans the whole visible face list, so tiles must not be tiny.
  static constexpr int kTileSize = 256;

  void collectVisibleFaces();
  bool faceBox(const Walker<Real>& walker, const VisibleFace<Real>& vf, const PixelRange& clip, Tri& t, P2 (&p)[3],
               PixelRange& box) const;
  void countEntries(const Walker<Real>& walker, const PixelRange& tile, Image& image, PassCounters& pass) const;
  template <class Consume>
  void castVisibleFace(Walker<Real>& walker, Lane& lane, const VisibleFace<Real>& vf, const PixelRange& clip,
                       Consume&& consume, WalkCounters& counters, PassCounters& pass);
  void compositeReentered(Lane& lane, Image& image, const PassCounters& pass) const;
  void castTile(const PixelRange& tile, const Integrator& integrator, Image& image, Lane& lane, bool alone,
                WalkCounters& counters, PassCounters& total);
  std::uint64_t heldBytes() const;
  void notePeakTotal(std::uint64_t extra = 0) { peakTotalBytes_ = std::max(peakTotalBytes_, heldBytes() + extra); }

  bool useNeighbours_;
  StorePolicy storePolicy_;
  std::size_t keptFaces_;  // StorePolicy::Ring (keepFaces): the ring's capacity in faces
  FaceOrder faceOrder_;
  const Mesh* mesh_ = nullptr;
  std::unique_ptr<Persistent> persistent_;
  std::unique_ptr<Frame> frame_;
  int width_ = 0, height_ = 0;
  std::uint64_t peakTotalBytes_ = 0;
};

template <class Real>
void VfRay<Real>::prepare(const Mesh& mesh, CountingResource& memory) {
  frame_.reset();
  persistent_.reset();
  mesh_ = &mesh;
  peakTotalBytes_ = 0;
  persistent_ = std::make_unique<Persistent>(mesh, memory, useNeighbours_);
  Persistent& ps = *persistent_;
  const std::uint32_t faces = std::uint32_t(trianglesPerCell(mesh.cellType));
  const std::size_t slots = mesh.cellCount() * faces;
  ps.faceSlots.assignExact(slots, kNoSlot);
  if (useNeighbours_) ps.neighbours.assignExact(slots, UseSet::kNoCell);
  // Find the boundary triangles (no other cell holds them), marking them in faceSlots first
  // so that boundaryFaces is allocated once at its exact size.
  std::size_t boundary = 0;
  for (std::uint32_t c = 0; c < mesh.cellCount(); ++c) {
    Tri tris[12];
    const int n = cellTriangles(mesh, c, tris);
    for (int t = 0; t < n; ++t) {
      const std::uint32_t key = c * faces + std::uint32_t(t);
      const std::uint32_t nb = ps.useSet.neighbour(mesh, c, tris[t]);
      if (useNeighbours_) ps.neighbours.v[key] = nb;
      if (nb == UseSet::kNoCell) ps.faceSlots.v[key] = kBoundaryMark, ++boundary;
    }
  }
  ps.boundaryFaces.reserveExact(boundary);
  for (std::uint32_t key = 0; key < slots; ++key)
    if (ps.faceSlots.v[key] == kBoundaryMark) ps.boundaryFaces.v.push_back(key), ps.faceSlots.v[key] = kNoSlot;
  frame_ = std::make_unique<Frame>(memory);
  notePeakTotal();
}

template <class Real>
void VfRay<Real>::collectVisibleFaces() {
  const Mesh& mesh = *mesh_;
  Frame& fr = *frame_;
  const auto& boundary = persistent_->boundaryFaces.v;
  const ViewPoint<Real>* vv = fr.viewVertices.v.data();
  const std::uint32_t faces = std::uint32_t(trianglesPerCell(mesh.cellType));
  auto point = [&](std::uint32_t v) { return P2{double(vv[v].u), double(vv[v].v)}; };
  fr.visibleFaces.reserveExact(boundary.size());
  for (const std::uint32_t key : boundary) {
    const Tri t = cellTriangle(mesh, key / faces, int(key % faces));
    // Outward and clockwise in view space: n·d < 0, facing the viewer.
    if (orient2dSign(point(t[0]), point(t[1]), point(t[2])) >= 0) continue;
    const double u = (double(vv[t[0]].u) + double(vv[t[1]].u) + double(vv[t[2]].u)) / 3;
    const double v = (double(vv[t[0]].v) + double(vv[t[1]].v) + double(vv[t[2]].v)) / 3;
    // The pixel under the centroid, clamped to the image (written so that a NaN gives 0: no
    // conversion of NaN to int).
    const int i = u > 0 ? int(std::min(std::floor(u), double(width_ - 1))) : 0;
    const int j = v > 0 ? int(std::min(std::floor(v), double(height_ - 1))) : 0;
    fr.visibleFaces.v.push_back({std::min({vv[t[0]].z, vv[t[1]].z, vv[t[2]].z}), key, screenOrderKey(i, j, width_)});
  }
  sortVisibleFaces(fr.visibleFaces.v, faceOrder_);
}

// The projected triangle of a visible face and its box of pixel centres within `clip`; false
// when the box is empty.
template <class Real>
bool VfRay<Real>::faceBox(const Walker<Real>& walker, const VisibleFace<Real>& vf, const PixelRange& clip, Tri& t,
                          P2 (&p)[3], PixelRange& box) const {
  const std::uint32_t faces = std::uint32_t(trianglesPerCell(mesh_->cellType));
  t = cellTriangle(*mesh_, vf.key / faces, int(vf.key % faces));
  for (int k = 0; k < 3; ++k) p[k] = walker.point(t[std::size_t(k)]);
  if (!pixelRange(std::min({p[0].u, p[1].u, p[2].u}), std::max({p[0].u, p[1].u, p[2].u}),
                  std::min({p[0].v, p[1].v, p[2].v}), std::max({p[0].v, p[1].v, p[2].v}), width_, height_, box))
    return false;
  box.i0 = std::max(box.i0, clip.i0), box.i1 = std::min(box.i1, clip.i1);
  box.j0 = std::max(box.j0, clip.j0), box.j1 = std::min(box.j1, clip.j1);
  return box.i0 <= box.i1 && box.j0 <= box.j1;
}

// Count in each pixel's alpha the visible faces that cover it, with the casting pass's own
// coverage decisions, before any walk: the caller cleared the image, and the count is all a
// pixel holds until its first piece. So a pixel entered more than once is known before its
// first walk, and every piece is walked once.
template <class Real>
void VfRay<Real>::countEntries(const Walker<Real>& walker, const PixelRange& tile, Image& image,
                               PassCounters& pass) const {
  std::uint64_t degenerate = 0;  // counted by the casting pass, which makes the same tests
  for (const auto& vf : frame_->visibleFaces.v) {
    Tri t;
    P2 p[3];
    PixelRange r;
    if (!faceBox(walker, vf, tile, t, p, r)) continue;
    TriangleCoverage(t[0], p[0], t[1], p[1], t[2], p[2], -1).forEach(r, degenerate, [&](int i, int j) {
      float& entries = image.pixel(i, j)[3];
      if (entries == 0) ++pass.rays;
      if (entries == 1) {
        ++pass.reenteredPixels;
        if (pass.i0 > pass.i1) pass.i0 = pass.i1 = i, pass.j0 = pass.j1 = j;
        pass.i0 = std::min(pass.i0, i), pass.i1 = std::max(pass.i1, i);
        pass.j0 = std::min(pass.j0, j), pass.j1 = std::max(pass.j1, j);
      }
      entries += 1;
    });
  }
}

// Cast the rays of one visible face: every pixel centre of its projected box (clipped to
// `clip`, the caller's tile) that it covers is walked to its boundary exit and the piece
// handed to `consume`. The lane's computedFaces is cleared first: its lifetime is one
// visible face.
template <class Real>
template <class Consume>
void VfRay<Real>::castVisibleFace(Walker<Real>& walker, Lane& lane, const VisibleFace<Real>& vf,
                                  const PixelRange& clip, Consume&& consume, WalkCounters& counters,
                                  PassCounters& pass) {
  Tri t;
  P2 p[3];
  PixelRange r;
  if (!faceBox(walker, vf, clip, t, p, r)) return;
  const Mesh& mesh = *mesh_;
  const std::uint32_t cell = vf.key / std::uint32_t(trianglesPerCell(mesh.cellType));
  lane.computedFaces.startVisibleFace();
  const Tri st = sortedTri(t);
  const ViewPoint<Real>* vv = frame_->viewVertices.v.data();
  const auto& s = mesh.scalars;
  const FaceParams<Real> entry =
      makeFaceParams<Real>(vv[st[0]], vv[st[1]], vv[st[2]], Real(s[st[0]]), Real(s[st[1]]), Real(s[st[2]]));
  const bool tets = mesh.cellType == CellType::Tet;
  // The face is clockwise (visible, orientation -1): the shared coverage makes
  // triangleHit's decisions, testing only the pixels next to an edge.
  TriangleCoverage(t[0], p[0], t[1], p[1], t[2], p[2], -1).forEach(r, counters.degenerateEvents, [&](int i, int j) {
    const P2 pc = Camera::pixelCenter(i, j);
    ++pass.entries;
    const Real zIn = entry.depthAt(pc), sIn = entry.scalarAt(pc);
    consume(i, j, tets ? walker.walkTet(cell, t[0], t[1], t[2], zIn, sIn, pc) : walker.walkHex(cell, zIn, sIn, pc));
  });
  pass.maxComputedFaces = std::max(pass.maxComputedFaces, lane.computedFaces.faces.v.size());
}

// Composite the re-entered pixels of a tile: each one's stored pieces in entry-depth order.
// A total order (colour breaks depth ties), so that a pixel's pieces composite the same
// whichever other pixels share the store (it holds one tile's, and tiles follow threads).
template <class Real>
void VfRay<Real>::compositeReentered(Lane& lane, Image& image, const PassCounters& pass) const {
  // A re-entered pixel whose pieces all round to zero stores none: it ends empty.
  for (int j = pass.j0; j <= pass.j1; ++j)
    for (int i = pass.i0; i <= pass.i1; ++i)
      if (image.pixel(i, j)[3] == kReentered) image.set(i, j, Rgba{});
  auto& pieces = lane.pixelPieces.v;
  std::sort(pieces.begin(), pieces.end(), [](const auto& x, const auto& y) {
    return std::tie(x.pixel, x.zIn, x.rgba.r, x.rgba.g, x.rgba.b, x.rgba.a) <
           std::tie(y.pixel, y.zIn, y.rgba.r, y.rgba.g, y.rgba.b, y.rgba.a);
  });
  for (std::size_t k = 0; k < pieces.size();) {
    const std::uint32_t pixel = pieces[k].pixel;
    Rgba acc;
    for (; k < pieces.size() && pieces[k].pixel == pixel; ++k) acc = over(acc, pieces[k].rgba);
    image.set(int(pixel % std::uint32_t(width_)), int(pixel / std::uint32_t(width_)), acc);
  }
}

// One tile: count the entries of its pixels, cast every visible face overlapping it in the
// frame's order (a pixel entered once takes its piece at once, the pieces of one
// entered more than once are stored), then composite the stored pieces in depth order.
// `alone`: the only thread, so the frame's peak can be noted at each growth of the store.
template <class Real>
void VfRay<Real>::castTile(const PixelRange& tile, const Integrator& integrator, Image& image, Lane& lane, bool alone,
                           WalkCounters& counters, PassCounters& total) {
  Persistent& ps = *persistent_;
  Frame& fr = *frame_;
  Walker<Real> walker(*mesh_, fr.viewVertices.v.data(), ps.useSet, useNeighbours_ ? ps.neighbours.v.data() : nullptr,
                      ps.faceSlots.v.data(), lane.computedFaces,
                      statistics() ? lane.creationCounts.v.data() : nullptr, integrator, counters);
  PassCounters pass;
  countEntries(walker, tile, image, pass);
  auto& pieces = lane.pixelPieces;
  pieces.v.clear();
  auto place = [&](int i, int j, const Piece<Real>& piece) {
    float* px = image.pixel(i, j);
    if (px[3] == 1.0f) {  // the pixel's only entry
      image.set(i, j, piece.rgba);
      return;
    }
    px[3] = kReentered;
    // A piece that rounds to zero in the float image changes nothing in any order.
    const Rgba& c = piece.rgba;
    if (float(c.r) == 0 && float(c.g) == 0 && float(c.b) == 0 && float(c.a) == 0) return;
    if (pieces.v.size() == pieces.v.capacity()) {
      const std::uint64_t transient = pieces.grow(pieces.v.size() + 1);
      if (alone) notePeakTotal(transient);
    }
    pieces.v.push_back({std::uint32_t(std::size_t(j) * width_ + i), piece.zIn, c});
  };
  for (const auto& vf : fr.visibleFaces.v) castVisibleFace(walker, lane, vf, tile, place, counters, pass);
  pass.reenteredPieces = pieces.v.size();
  if (pass.reenteredPixels > 0) compositeReentered(lane, image, pass);
  total.add(pass);
}

template <class Real>
void VfRay<Real>::render(const View& view, const Integrator& integrator, Image& image, FrameStats& stats) {
  const Mesh& mesh = *mesh_;
  Persistent& ps = *persistent_;
  Frame& fr = *frame_;
  const Camera camera(view);
  width_ = view.imageWidth;
  height_ = view.imageHeight;
  const std::size_t slots = ps.faceSlots.v.size();

  // Allocate the per-frame structures (kept between frames of the same size).
  fr.viewVertices.assignExact(mesh.points.size(), {});
  projectVertices<Real>(camera, mesh, fr.viewVertices.v);
  const TileGrid grid = TileGrid::forThreads(width_, height_, cutThreads(), kTileSize);
  const int threadCount = threadsFor(share().count(grid.count()), threads());
  while (int(fr.lanes.size()) < threadCount) fr.lanes.push_back(std::make_unique<Lane>(fr.memory));
  for (int t = 0; t < threadCount; ++t) {
    Lane& lane = *fr.lanes[std::size_t(t)];
    // The histogram's counters cost a timed frame a reset and a scattered increment per
    // creation (on SPX 2 % of its instructions and 20 % of its LL misses): statistics frames only.
    if (statistics()) lane.creationCounts.assignExact(slots, 0);
    lane.computedFaces.policy = storePolicy_;
    lane.computedFaces.ring = keptFaces_;
    lane.computedFaces.startFrame();
  }
  collectVisibleFaces();
  notePeakTotal();

  PerThread<WalkCounters> laneCounters(threadCount);
  PerThread<PassCounters> lanePasses(threadCount);
  const bool alone = threadCount == 1;
  stats.threads = parallelTiles(grid, share(), threadCount, [&](const PixelRange& tile, int t) {
    const std::size_t k = std::size_t(t);
    castTile(tile, integrator, image, *fr.lanes[k], alone, laneCounters[k], lanePasses[k]);
  });
  WalkCounters counters;
  PassCounters pass;
  std::uint64_t transientBytes = 0;
  for (int t = 0; t < threadCount; ++t) {
    const WalkCounters& c = laneCounters[std::size_t(t)];
    counters.cellSteps += c.cellSteps, counters.segments += c.segments, counters.facesCreated += c.facesCreated;
    counters.degenerateEvents += c.degenerateEvents, counters.lostWalks += c.lostWalks;
    pass.add(lanePasses[std::size_t(t)]);
    // One thread: its transients come one at a time; several: they may coincide.
    const std::uint64_t laneTransient = fr.lanes[std::size_t(t)]->transientBytes();
    transientBytes = alone ? std::max(transientBytes, laneTransient) : transientBytes + laneTransient;
  }
  // computedFaces grew during the walks while everything else was held.
  notePeakTotal(transientBytes);

  stats.rays += pass.rays;
  stats.cellSteps += counters.cellSteps;
  stats.segments += counters.segments;
  stats.facesCreated += counters.facesCreated;
  stats.degenerateEvents += counters.degenerateEvents;
  stats.unresolvedPixels += counters.lostWalks;
  // The histogram counts creations per face over the frame: the lanes' counts summed.
  if (statistics()) {
    auto& counts = fr.lanes[0]->creationCounts.v;
    for (int t = 1; t < threadCount; ++t) {
      const auto& more = fr.lanes[std::size_t(t)]->creationCounts.v;
      for (std::size_t k = 0; k < counts.size(); ++k)
        counts[k] = std::uint16_t(std::min<std::uint32_t>(0xffff, std::uint32_t(counts[k]) + more[k]));
    }
    for (const std::uint16_t n : counts)
      if (n) stats.addHistogram(n);
  }
  const double visible = double(fr.visibleFaces.v.size());
  stats.extra["visibleFaces"] += visible;
  stats.extra["maxComputedFaces"] = std::max(stats.extra["maxComputedFaces"], double(pass.maxComputedFaces));
  stats.extra["pixelsPerVisibleFace"] += visible > 0 ? double(pass.entries) / visible : 0.0;
  stats.extra["deferredPixels"] += double(pass.reenteredPixels);
  stats.extra["deferredPieces"] += double(pass.reenteredPieces);
  stats.nanPixels = image.nanPixels();
}

template <class Real>
std::uint64_t VfRay<Real>::heldBytes() const {
  std::uint64_t sum = 0;
  if (persistent_) {
    const Persistent& ps = *persistent_;
    sum += ps.useSet.bytes() + ps.faceSlots.bytes() + ps.boundaryFaces.bytes() + ps.neighbours.bytes();
  }
  if (frame_) {
    const Frame& fr = *frame_;
    // creationCounts is statistics, counted apart (memory()).
    sum += fr.viewVertices.bytes() + fr.visibleFaces.bytes();
    for (const auto& lane : fr.lanes) sum += lane->bytes();
  }
  return sum;
}

template <class Real>
MemoryReport VfRay<Real>::memory() const {
  MemoryReport r;
  if (!persistent_) return r;
  const Persistent& ps = *persistent_;
  const Frame& fr = *frame_;
  auto add = [&](const char* name, Lifetime lifetime, const auto& tracked) {
    r.entries.push_back({name, lifetime, tracked.bytes(), std::max(tracked.peakBytes, tracked.bytes())});
  };
  r.entries.push_back({"useSetOffsets", Lifetime::Persistent, ps.useSet.offsetBytes(), ps.useSet.offsetBytes()});
  r.entries.push_back({"useSetCells", Lifetime::Persistent, ps.useSet.cellBytes(), ps.useSet.cellBytes()});
  add("faceSlots", Lifetime::Persistent, ps.faceSlots);
  add("boundaryFaces", Lifetime::Persistent, ps.boundaryFaces);
  if (useNeighbours_) add("neighbours", Lifetime::Persistent, ps.neighbours);
  add("viewVertices", Lifetime::PerFrame, fr.viewVertices);
  add("visibleFaces", Lifetime::PerFrame, fr.visibleFaces);
  // Per-thread structures: one entry each, with the bytes of every thread's copy.
  for (const auto& lane : fr.lanes) {
    MemoryReport mine;
    std::swap(mine.entries, r.entries);
    add("pixelPieces", Lifetime::PerFrame, lane->pixelPieces);
    add("computedFaces", storePolicy_ != StorePolicy::Paper ? Lifetime::PerFrame : Lifetime::PerVisibleFace, lane->computedFaces.faces);
    add("creationCounts", Lifetime::PerFrame, lane->creationCounts);
    r.entries.back().account = Account::Statistics;
    std::swap(mine.entries, r.entries);
    mergeMemoryEntries(r.entries, mine.entries);
    r.statisticsPeakBytes += std::max(lane->creationCounts.peakBytes, lane->creationCounts.bytes());
  }
  r.peakTotalBytes = std::max(peakTotalBytes_, heldBytes());
  return r;
}

}  // namespace

std::unique_ptr<Renderer> makeVfRay(Options& options) {
  const std::string precision = options.take("precision", "double", {"double", "float"});
  const bool neighbours = options.takeBool("neighbours", false);
  // keepFaces=KIB: computedFaces as a ring of that many KiB kept for the whole frame (at least
  // 1 KiB: a hex's 12 faces must fit at once); 0: the store policy of faceStore.
  const std::size_t keepBytes = std::size_t(options.takeInt("keepFaces", 0, 0, 1 << 20)) * 1024;
  // faceStore=paper: emptied for every visible face; recycle: the same buffer kept (vfray_structures.h).
  const std::string store = options.take("faceStore", "paper", {"paper", "recycle"});
  if (keepBytes > 0 && store == "recycle")
    throw InputError("--option keepFaces and --option faceStore=recycle: give one store policy, not both");
  const StorePolicy policy = keepBytes > 0 ? StorePolicy::Ring : store == "recycle" ? StorePolicy::Recycle : StorePolicy::Paper;
  // faceOrder=depth: the paper's (nearest vertex first); screen: screen_order.h.
  const FaceOrder order = options.take("faceOrder", "screen", {"screen", "depth"}) == "depth" ? FaceOrder::Depth
                                                                                           : FaceOrder::Screen;
  if (precision == "float")
    return std::make_unique<VfRay<float>>(neighbours, policy, keepBytes / sizeof(ComputedFace<float>), order);
  return std::make_unique<VfRay<double>>(neighbours, policy, keepBytes / sizeof(ComputedFace<double>), order);
}

}  // namespace umvr
