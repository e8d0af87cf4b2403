// VF-Ray's inner loop: the walk of one pixel ray from a visible face to a boundary exit,
// cell to cell, with faces created in computedFaces on first use and loaded through the
// cell's face slot afterwards. Everything here is inlined into the per-visible-face loop
// of vfray.cpp: no allocation (except computedFaces' amortised growth), no virtual call.
#pragma once
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>

#include "../common/cell_topology.h"
#include "../common/face_params.h"
#include "../common/integrator.h"
#include "../common/mesh.h"
#include "../common/predicates.h"
#include "../common/tet_exit.h"
#include "../common/use_set.h"
#include "vfray_structures.h"

namespace umvr::vfray {

// Triangle `lf` of cell c in its outward orientation (tet face opposite vertex lf, or hex
// triangle lf of cellTriangles).
inline Tri cellTriangle(const Mesh& mesh, std::uint32_t c, int lf) {
  const std::uint32_t* v = mesh.cell(c);
  if (mesh.cellType == CellType::Tet)
    return {v[kTetFaces[lf][0]], v[kTetFaces[lf][1]], v[kTetFaces[lf][2]]};
  Tri tris[12];
  cellTriangles(mesh, c, tris);
  return tris[lf];
}

template <class Real>
class Walker {
 public:
  using Face = ComputedFace<Real>;

  // `creations`: the thread's creation counts (statistics frames), or nullptr (none counted).
  Walker(const Mesh& mesh, const ViewPoint<Real>* view, const UseSet& useSet, const std::uint32_t* neighbours,
         std::uint32_t* slots, FaceStore<Real>& store, std::uint16_t* creations, const Integrator& integrator,
         WalkCounters& counters)
      : mesh_(mesh),
        view_(view),
        useSet_(useSet),
        neighbours_(neighbours),
        slots_(slots),
        store_(store),
        faces_(store.faces.v),
        creations_(creations),
        integrator_(integrator),
        counters_(counters),
        maxSteps_(4 * std::uint64_t(mesh.cellCount()) + 16) {}

  P2 point(std::uint32_t v) const { return {double(view_[v].u), double(view_[v].v)}; }

  // Walk a tetrahedral mesh from cell c, entered through its outward triangle (x, y, z) —
  // clockwise in view space with p inside — at depth zIn with scalar sIn. The exit is the
  // shared tetExit (two or three orientation tests per cell).
  Piece<Real> walkTet(std::uint32_t c, std::uint32_t x, std::uint32_t y, std::uint32_t z, Real zIn, Real sIn,
                      P2 p) {
    Piece<Real> piece{{}, zIn, zIn};
    SegmentCarry carry;
    auto at = [this](std::uint32_t w) { return point(w); };
    for (std::uint64_t step = 0; step < maxSteps_; ++step) {
      const TetExit e = tetExit(mesh_.cell(c), x, y, z, at, p);
      if (e.degenerate) ++counters_.degenerateEvents;
      // No back face holds p: lost, counted (only an invalid mesh, e.g. a folded cell).
      if (e.face < 0) break;
      const std::uint32_t a = e.a, b = e.b, d = e.d;
      const Face& f = face(c * 4 + std::uint32_t(e.face), c, Tri{b, a, d});
      const Real zOut = f.params.depthAt(p), sOut = f.params.scalarAt(p);
      const std::uint32_t next = f.neighbour;
      integrate(zIn, zOut, sIn, sOut, piece.rgba, carry);
      piece.zOut = zOut;
      if (next == UseSet::kNoCell || integrator_.done(piece.rgba)) return piece;
      c = next, x = a, y = b, z = d, zIn = zOut, sIn = sOut;
    }
    ++counters_.lostWalks;
    return piece;
  }

  // Walk a hexahedral mesh from cell c entered at depth zIn with scalar sIn. A non-planar
  // hex may hold p in two back triangles (the ray leaves, re-enters and leaves again); the
  // exit is the nearest back hit at or beyond the entry depth (the ray's next crossing).
  Piece<Real> walkHex(std::uint32_t c, Real zIn, Real sIn, P2 p) {
    Piece<Real> piece{{}, zIn, zIn};
    SegmentCarry carry;
    for (std::uint64_t step = 0; step < maxSteps_; ++step) {
      Tri tris[12];
      cellTriangles(mesh_, c, tris);
      std::uint32_t best = kNoSlot, deepest = kNoSlot;
      Real bestZ = 0, deepestZ = 0;
      for (std::uint32_t t = 0; t < 12; ++t) {
        const Tri& tr = tris[t];
        if (triangleHit(tr[0], point(tr[0]), tr[1], point(tr[1]), tr[2], point(tr[2]), p,
                        counters_.degenerateEvents) != 1)
          continue;
        const std::uint32_t at = faceIndex(c * 12 + t, c, tr);
        const Real z = faces_[at].params.depthAt(p);
        if (z >= zIn && (best == kNoSlot || z < bestZ)) best = at, bestZ = z;
        if (deepest == kNoSlot || z > deepestZ) deepest = at, deepestZ = z;
      }
      // Rounding may put the only remaining exit a hair in front of the entry.
      if (best == kNoSlot) best = deepest;
      if (best == kNoSlot) break;  // no back face holds p: lost
      const Face& f = faces_[best];
      const Real zOut = f.params.depthAt(p), sOut = f.params.scalarAt(p);
      const std::uint32_t next = f.neighbour;
      integrate(zIn, zOut, sIn, sOut, piece.rgba, carry);
      piece.zOut = std::max(zOut, zIn);
      if (next == UseSet::kNoCell || integrator_.done(piece.rgba)) return piece;
      c = next, zIn = std::max(zOut, zIn), sIn = sOut;
    }
    ++counters_.lostWalks;
    return piece;
  }

 private:
  void integrate(Real zIn, Real zOut, Real sIn, Real sOut, Rgba& rgba, SegmentCarry& carry) {
    const Real length = zOut > zIn ? zOut - zIn : Real(0);
    integrator_.segment(double(length), double(sIn), double(sOut), rgba, carry);
    ++counters_.cellSteps;
    ++counters_.segments;
  }

  // The computed face of slot `key` (cell c's triangle t), created when the store does not
  // hold it (first use in the current visible face; with keepFaces, in the frame since it was
  // last overwritten). The reference is valid until the next creation.
  const Face& face(std::uint32_t key, std::uint32_t c, const Tri& t) { return faces_[faceIndex(key, c, t)]; }

  std::uint32_t faceIndex(std::uint32_t key, std::uint32_t c, const Tri& t) {
    // Slots are shared by the threads (each with its own computedFaces): a slot another
    // thread wrote fails the owner check here and the face is created again, so relaxed
    // atomic access (a plain load and store on x86) is all that is needed.
    const std::uint32_t s = std::atomic_ref(slots_[key]).load(std::memory_order_relaxed);
    if (s < faces_.size() && faces_[s].owner == key) return s;
    return create(key, c, t);
  }

  // Out of line: the step's loop stays small (inlined, it took faceIndex out of the loop with
  // it, +30 instructions per step on the Blunt Fin).
  [[gnu::noinline]] std::uint32_t create(std::uint32_t key, std::uint32_t c, const Tri& t) {
    const Tri st = sortedTri(t);
    const ViewPoint<Real>&a = view_[st[0]], &b = view_[st[1]], &cc = view_[st[2]];
    const auto& s = mesh_.scalars;
    Face f{makeFaceParams<Real>(a, b, cc, Real(s[st[0]]), Real(s[st[1]]), Real(s[st[2]])),
           neighbours_ ? neighbours_[key] : useSet_.neighbour(mesh_, c, t), key};
    const std::uint32_t at = store_.add(f);
    std::atomic_ref(slots_[key]).store(at, std::memory_order_relaxed);
    ++counters_.facesCreated;
    if (creations_ && creations_[key] != 0xffff) ++creations_[key];  // the thread's own counts
    return at;
  }

  const Mesh& mesh_;
  const ViewPoint<Real>* view_;
  const UseSet& useSet_;
  const std::uint32_t* neighbours_;
  std::uint32_t* slots_;
  FaceStore<Real>& store_;
  const std::pmr::vector<Face>& faces_;
  std::uint16_t* creations_;
  const Integrator& integrator_;
  WalkCounters& counters_;
  std::uint64_t maxSteps_;
};

}  // namespace umvr::vfray
