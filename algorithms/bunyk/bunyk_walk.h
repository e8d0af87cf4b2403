// Bunyk's inner loop: one pixel ray walked through its sorted entry list, cell to cell.
// The exit of a cell is the nearest intersection beyond the current depth among the cell's
// other faces whose projection contains the pixel centre under a closed (>= 0) edge-function
// test in the frame's precision (see ExitChoice for the one refinement). No perturbation, no
// case analysis of vertices and edges: that is Bunyk's method, and the comparison with the
// exact predicates is the point.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "../common/integrator.h"
#include "../common/stats.h"
#include "bunyk_renderer.h"

namespace umvr {

// A vertex relative to the pixel centre, (a - p), in the frame's precision.
template <class Real>
struct BunykRel {
  Real u, v;
};
template <class Real>
inline BunykRel<Real> bunykRelative(const ViewPoint<Real>& a, Real pu, Real pv) {
  return {a.u - pu, a.v - pv};
}

// The edge function of the edge a -> b at the pixel centre p, (a - p) × (b - p), which equals
// (b - a) × (p - a) in exact arithmetic. Written on the vertices relative to p it is exactly
// antisymmetric in rounded arithmetic too (bunykEdge(b, a) == -bunykEdge(a, b): the products
// are the same two, subtracted the other way), so every face sharing an edge sees the same
// value up to sign whichever way it walks the edge: a pixel centre on an edge is on it for
// all of them, not inside one and outside the other by rounding, with no ordering of the ids.
template <class Real>
inline Real bunykEdge(BunykRel<Real> a, BunykRel<Real> b) {
  return a.u * b.v - a.v * b.u;
}

// Closed inside test: on an edge or a vertex counts as inside (no tie-breaking rule).
template <class Real>
inline bool bunykInside(Real e0, Real e1, Real e2) {
  return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

// bunykInside(e0, e1, -e2) without forming -e2 (the same answer, NaN and -0 included).
template <class Real>
inline bool bunykInsideFlipped(Real e0, Real e1, Real e2) {
  return (e0 >= 0 && e1 >= 0 && e2 <= 0) || (e0 <= 0 && e1 <= 0 && e2 >= 0);
}

template <class Real>
class BunykWalker {
 public:
  // A walk that makes no progress in depth for this many steps has lost its way.
  static constexpr int kMaxStalledSteps = 64;

  BunykWalker(const Mesh& mesh, const BunykTopology<Real>& topology, const BunykFrame<Real>& frame,
              const Integrator& integrator, int width, bool nearestOnly)
      : mesh_(mesh),
        faces_(topology.faces.data()),
        cellFaces_(topology.cellFaces.data()),
        view_(frame.viewVertices.data()),
        records_(topology.records.data()),
        offsets_(frame.pixelEntryOffsets.data()),
        entries_(frame.pixelEntries.data()),
        integrator_(integrator),
        width_(width),
        nearestOnly_(nearestOnly),
        tets_(mesh.cellType == CellType::Tet),
        maxSteps_(2 * std::uint64_t(mesh.cellCount()) + 64) {}

  Rgba trace(int i, int j, FrameStats& stats) const {
    Rgba px;
    const std::size_t pixel = std::size_t(j) * std::size_t(width_) + std::size_t(i);
    const std::uint32_t first = offsets_[pixel], last = offsets_[pixel + 1];
    if (first == last) return px;
    ++stats.rays;
    const P2 p = Camera::pixelCenter(i, j);
    const Real pu = Real(p.u), pv = Real(p.v);
    Real farDepth = -std::numeric_limits<Real>::infinity();  // depth of the last boundary exit
    std::uint64_t steps = 0;
    int stalled = 0;  // consecutive zero-length steps
    SegmentCarry carry;
    for (std::uint32_t k = first; k < last; ++k) {
      const BunykEntry<Real> entry = entries_[k];
      if (entry.depth < farDepth) continue;  // an entry the previous walk already passed
      std::uint32_t face = entry.face;
      const BunykFaceCells& entryCells = records_[face].cells;
      std::uint32_t cell = entryCells.cell[0] != kNoCell ? entryCells.cell[0] : entryCells.cell[1];
      Real depth = entry.depth;
      Real scalar = records_[face].plane.scalarAt(p);
      for (;;) {
        Real exitDepth;
        const std::uint32_t exit =
            tets_ ? tetExit(cell, face, pu, pv, depth, exitDepth, stats) : cellExit(cell, face, pu, pv, depth, exitDepth, stats);
        stalled = exitDepth > depth ? 0 : stalled + 1;
        if (exit == kNoFace || ++steps > maxSteps_ || stalled > kMaxStalledSteps) {
          ++stats.unresolvedPixels;  // the walk cannot continue: end the ray
          return px;
        }
        const BunykFaceRecord<Real>& exitRecord = records_[exit];
        const Real exitScalar = exitRecord.plane.scalarAt(p);
        integrator_.segment(std::max(0.0, double(exitDepth) - double(depth)), double(scalar), double(exitScalar), px, carry);
        ++stats.segments;
        ++stats.cellSteps;
        if (integrator_.done(px)) return px;
        const std::uint32_t next = exitRecord.cells.other(cell);
        if (next == kNoCell) {
          farDepth = exitDepth;
          break;
        }
        cell = next, face = exit, depth = exitDepth, scalar = exitScalar;
      }
    }
    return px;
  }

 private:
  // The choice of exit among the candidate faces (those whose projection holds the pixel).
  // In exact arithmetic an exit lies at or beyond the current depth; one at the current
  // depth (a face sharing with the entry face the edge or vertex the ray passes through) is
  // a zero-length step, taken only when the cell has no exit beyond — else a ray along an
  // edge would step around the edge's cells for ever. "At" means within the rounding error
  // of the plane evaluation, which is all the plain arithmetic can tell. With exit=nearest
  // the rule is the paper's as written: the nearest candidate at or beyond the current depth.
  struct ExitChoice {
    Real beyond = std::numeric_limits<Real>::infinity(), at = std::numeric_limits<Real>::infinity();
    std::uint32_t beyondFace = kNoFace, atFace = kNoFace;
    bool tieBeyond = false, tieAt = false;  // another candidate at the chosen depth
  };
  void consider(std::uint32_t f, Real pu, Real pv, Real depth, ExitChoice& c) const {
    const FaceParams<Real>& fp = records_[f].plane;
    const Real z = fp.zu * pu + fp.zv * pv + fp.z0;
    const Real tol = Real(8) * std::numeric_limits<Real>::epsilon() *
                     (std::abs(fp.zu * pu) + std::abs(fp.zv * pv) + std::abs(fp.z0) + std::abs(depth));
    if (nearestOnly_ ? z >= depth : z > depth + tol) {
      if (z < c.beyond) {
        c.beyond = z, c.beyondFace = f, c.tieBeyond = false;
      } else if (z == c.beyond) {
        c.tieBeyond = true;
      }
    } else if (!nearestOnly_ && z >= depth - tol) {
      if (z < c.at) {
        c.at = z, c.atFace = f, c.tieAt = false;
      } else if (z == c.at) {
        c.tieAt = true;
      }
    }
  }
  std::uint32_t choose(const ExitChoice& c, Real depth, Real& exitDepth, bool onEdge, FrameStats& stats) const {
    stats.degenerateEvents += std::uint64_t(onEdge);
    if (c.beyondFace != kNoFace) {
      stats.degenerateEvents += std::uint64_t(c.tieBeyond);
      exitDepth = c.beyond;
      return c.beyondFace;
    }
    stats.degenerateEvents += std::uint64_t(c.atFace != kNoFace) + std::uint64_t(c.tieAt);
    exitDepth = std::max(c.at, depth);
    return c.atFace;
  }

  // Tetrahedron: the six edge functions of the cell's four projected vertices serve all
  // four faces (face k is opposite local vertex k, kTetFaces order: 0 {e12, e23, -e13},
  // 1 {e03, -e23, -e02}, 2 {e01, e13, -e03}, 3 {e02, -e12, -e01}). The closed test is the
  // same under negating all three edges, so each face reads as two edges and one negated
  // (bunykInsideFlipped), with no negated copies. Forced inline into trace: GCC kept it a
  // call, with the exit choice through memory (22 instructions a step, stop 12).
  [[gnu::always_inline]] std::uint32_t tetExit(std::uint32_t cell, std::uint32_t entryFace, Real pu, Real pv,
                                               Real depth, Real& exitDepth, FrameStats& stats) const {
    const std::uint32_t* cv = mesh_.cell(cell);
    const BunykRel<Real> a = bunykRelative(view_[cv[0]], pu, pv), b = bunykRelative(view_[cv[1]], pu, pv);
    const BunykRel<Real> c = bunykRelative(view_[cv[2]], pu, pv), d = bunykRelative(view_[cv[3]], pu, pv);
    const Real e01 = bunykEdge(a, b), e02 = bunykEdge(a, c), e03 = bunykEdge(a, d);
    const Real e12 = bunykEdge(b, c), e13 = bunykEdge(b, d), e23 = bunykEdge(c, d);
    const std::uint32_t* cf = cellFaces_ + std::size_t(cell) * 4;
    ExitChoice choice;
    bool onEdge = false;
    auto face = [&](int k, Real x, Real y, Real negated) __attribute__((always_inline)) {
      if (cf[k] == entryFace || !bunykInsideFlipped(x, y, negated)) return;
      onEdge |= x == 0 || y == 0 || negated == 0;
      consider(cf[k], pu, pv, depth, choice);
    };
    face(0, e12, e23, e13);
    face(1, e23, e02, e03);
    face(2, e01, e13, e03);
    face(3, e12, e01, e02);
    return choose(choice, depth, exitDepth, onEdge, stats);
  }

  // Any cell (hexahedra: 12 triangles): each face's own vertices.
  std::uint32_t cellExit(std::uint32_t cell, std::uint32_t entryFace, Real pu, Real pv, Real depth, Real& exitDepth,
                         FrameStats& stats) const {
    const int perCell = trianglesPerCell(mesh_.cellType);
    const std::uint32_t* cf = cellFaces_ + std::size_t(cell) * std::size_t(perCell);
    ExitChoice choice;
    bool onEdge = false;
    for (int k = 0; k < perCell; ++k) {
      const std::uint32_t f = cf[k];
      if (f == entryFace) continue;
      const BunykFace& face = faces_[f];
      const BunykRel<Real> a = bunykRelative(view_[face.v[0]], pu, pv), b = bunykRelative(view_[face.v[1]], pu, pv),
                           c = bunykRelative(view_[face.v[2]], pu, pv);
      const Real e0 = bunykEdge(a, b), e1 = bunykEdge(b, c), e2 = bunykEdge(c, a);
      if (!bunykInside(e0, e1, e2)) continue;
      onEdge |= e0 == 0 || e1 == 0 || e2 == 0;
      consider(f, pu, pv, depth, choice);
    }
    return choose(choice, depth, exitDepth, onEdge, stats);
  }

  const Mesh& mesh_;
  const BunykFace* faces_;
  const std::uint32_t* cellFaces_;
  const ViewPoint<Real>* view_;
  const BunykFaceRecord<Real>* records_;
  const std::uint32_t* offsets_;
  const BunykEntry<Real>* entries_;
  const Integrator& integrator_;
  int width_;
  bool nearestOnly_;  // exit=nearest: the paper's plain rule, no zero-length fallback
  bool tets_;
  std::uint64_t maxSteps_;
};

}  // namespace umvr
