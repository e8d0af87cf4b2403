#include "predicates.h"

#include <gtest/gtest.h>

#include <random>

#include "cell_topology.h"
#include "synthetic.h"
#include "view.h"

namespace umvr {
namespace {

// Exact reference on points whose coordinates are integers (< 2^53) times 2^-40: the
// determinant is an integer times 2^-80, computed exactly in 128-bit integers.
int exactSign(P2 a, P2 b, P2 c) {
  auto I = [](double x) { return (__int128)std::llround(std::ldexp(x, 40)); };
  const __int128 d = (I(b.u) - I(a.u)) * (I(c.v) - I(a.v)) - (I(b.v) - I(a.v)) * (I(c.u) - I(a.u));
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

TEST(Predicates, Orient2dIsExactOnNearlyCollinearPoints) {
  std::mt19937_64 rng(1);
  // Products of the differences reach 2^95 units while the determinant is ~2^45: far below
  // one rounding error of plain double arithmetic.
  std::uniform_int_distribution<long> coord(-(1L << 50), 1L << 50), step(-(1L << 44), 1L << 44), tiny(-3, 3);
  int zeros = 0, naiveWrong = 0;
  for (int n = 0; n < 200000; ++n) {
    // c on (or within a few ulps of) the line through a and b.
    const long ax = coord(rng), ay = coord(rng), dx = step(rng), dy = step(rng);
    const long k = std::uniform_int_distribution<long>(-120, 120)(rng);
    auto P = [](long x, long y) { return P2{std::ldexp(double(x), -40), std::ldexp(double(y), -40)}; };
    const P2 a = P(ax, ay), b = P(ax + dx, ay + dy), c = P(ax + k * dx + tiny(rng), ay + k * dy + tiny(rng));
    const int s = orient2dSign(a, b, c);
    ASSERT_EQ(s, exactSign(a, b, c));
    zeros += s == 0;
    const double naive = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
    naiveWrong += (naive > 0 ? 1 : naive < 0 ? -1 : 0) != s;
  }
  EXPECT_GT(zeros, 1000);       // the sample really has exactly collinear triples
  EXPECT_GT(naiveWrong, 100);   // and cases plain double arithmetic gets wrong
}

// The shared fast path (filter, then an exact 0 for coincident points) against exact
// arithmetic alone, on triples with coincident points, collinear ones and general ones.
TEST(Predicates, FastPathAgreesWithExactArithmetic) {
  std::mt19937_64 rng(4);
  std::uniform_int_distribution<int> coord(-3, 3), pick(0, 3);
  int coincident = 0;
  for (int n = 0; n < 100000; ++n) {
    P2 q[3];
    for (P2& x : q) x = {coord(rng) * 0.75, coord(rng) * 0.5};
    if (pick(rng) == 0) q[pick(rng) % 3] = q[(n + 1) % 3];
    coincident += (q[0].u == q[1].u && q[0].v == q[1].v) || (q[1].u == q[2].u && q[1].v == q[2].v) ||
                  (q[0].u == q[2].u && q[0].v == q[2].v);
    ASSERT_EQ(orient2dSign(q[0], q[1], q[2]), orient2dExact(q[0], q[1], q[2]));
    ASSERT_EQ(orient2dSign(q[0], q[1], q[2]), exactSign(q[0], q[1], q[2]));
  }
  EXPECT_GT(coincident, 10000);  // the sample really has coincident vertices
}

// A projected edge of zero length (a grid line along the view) has side 0 and counts as a
// degenerate event, as the perturbation defines it, in either direction.
TEST(Predicates, ZeroLengthEdgeHasSideZero) {
  const P2 a{1.5, 2.5}, p{3.25, -1.0};
  bool degenerate = false;
  EXPECT_EQ(edgeSideCanonical(4, a, 9, a, p, degenerate), 0);
  EXPECT_TRUE(degenerate);
  degenerate = false;
  EXPECT_EQ(edgeSideCanonical(9, a, 4, a, p, degenerate), 0);
  EXPECT_TRUE(degenerate);
}

// triangleHitOriented (the orientation computed once per face) is triangleHit, answers and
// degenerate counts, on lattice triangles whose edges pass through pixel centres.
TEST(Predicates, TriangleHitOrientedIsTriangleHit) {
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> coord(0, 6);
  std::uint64_t degOriented = 0, degPlain = 0;
  int hits = 0;
  for (int n = 0; n < 20000; ++n) {
    const P2 a{double(coord(rng)), double(coord(rng))}, b{double(coord(rng)), double(coord(rng))},
        c{double(coord(rng)), double(coord(rng))}, p{double(coord(rng)), double(coord(rng))};
    const int area = orient2dSign(a, b, c);
    const int plain = triangleHit(3, a, 1, b, 2, c, p, degPlain);
    if (area == 0) {
      EXPECT_EQ(plain, 0);
      continue;
    }
    ASSERT_EQ(triangleHitOriented(3, a, 1, b, 2, c, area, p, degOriented), plain);
    hits += plain != 0;
  }
  EXPECT_EQ(degOriented, degPlain);
  EXPECT_GT(degPlain, 1000u);
  EXPECT_GT(hits, 1000);
}

TEST(Predicates, PerturbedEdgeSideIsNeverZeroAndAntisymmetric) {
  const P2 a{0, 0}, b{2, 2};
  for (P2 p : {P2{1, 1}, P2{0, 0}, P2{2, 2}, P2{3, 3}, P2{-1, -1}}) {
    bool deg = false;
    const int s = edgeSide(a, b, p, deg);
    EXPECT_TRUE(deg);
    EXPECT_NE(s, 0);
    bool deg2 = false;
    EXPECT_EQ(edgeSide(b, a, p, deg2), -s);
  }
}

// A lattice triangulation of a square: every sample point strictly inside the square,
// including lattice vertices and edge midpoints, lies in exactly one triangle.
TEST(Predicates, LatticeTrianglesCoverEachInteriorPointOnce) {
  const int n = 6;
  std::vector<P2> pts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) pts.push_back({double(i), double(j)});
  auto id = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  std::vector<Tri> tris;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Alternate the diagonal so that vertices of degree 4 and 8 both occur.
      if ((i + j) % 2) {
        tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  std::uint64_t deg = 0;
  for (int j = 1; j < 2 * n; ++j)
    for (int i = 1; i < 2 * n; ++i) {
      const P2 p{i * 0.5, j * 0.5};
      int hits = 0;
      for (const Tri& t : tris) hits += triangleHit(t[0], pts[t[0]], t[1], pts[t[1]], t[2], pts[t[2]], p, deg) != 0;
      EXPECT_EQ(hits, 1) << "point " << p.u << "," << p.v;
    }
  EXPECT_GT(deg, 0u);
}

// For every tet whose silhouette holds the (perturbed) point, exactly one front and one back
// face hold it — including points on projected vertices and edges.
TEST(Predicates, TetSilhouetteHasOneEntryAndOneExit) {
  Mesh m = makeShape("cube", 3, GridSplit::Tet6);
  transformMesh(m, 3.0, {0, 0, 0});
  for (Vec3 dir : {Vec3{0, 0, -1}, Vec3{-1, -1, -1}, Vec3{1, 1, 0}, Vec3{-0.3, 0.2, -1}}) {
    View v = fitView(m, dir, std::fabs(dir.z) < 1e-9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}, 41, 41, 0.0);
    const Camera cam(v);
    std::vector<P2> uv;
    for (const Vec3& p : m.points) {
      const Vec3 q = cam.project(p);
      uv.push_back({q.x, q.y});
    }
    std::uint64_t deg = 0;
    std::vector<P2> samples;
    for (int j = 0; j < 41; ++j)
      for (int i = 0; i < 41; ++i) samples.push_back(Camera::pixelCenter(i, j));
    for (const P2& q : uv) samples.push_back(q);  // exactly on projected vertices
    for (std::size_t c = 0; c < m.cellCount(); ++c) {
      Tri tris[12];
      const int nt = cellTriangles(m, c, tris);
      for (const P2& p : samples) {
        int front = 0, back = 0;
        for (int t = 0; t < nt; ++t) {
          const int s = triangleHit(tris[t][0], uv[tris[t][0]], tris[t][1], uv[tris[t][1]], tris[t][2], uv[tris[t][2]], p, deg);
          front += s < 0;
          back += s > 0;
        }
        ASSERT_EQ(front, back);
        ASSERT_LE(front, 1);
      }
    }
  }
}

}  // namespace
}  // namespace umvr
