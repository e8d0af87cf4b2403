#include "tet_exit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>

#include "cell_topology.h"

namespace umvr {
namespace {

// On small integer tets and lattice points (rays through vertices, along edges and in face
// planes), from every face that holds p as a front face, tetExit finds the one back face that
// triangleHit says holds p, with its vertices in the order the cell across enters by.
TEST(TetExit, IsTriangleHitOnTheBackFacesOnDegenerateLattices) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 3);
  std::uniform_int_distribution<std::uint32_t> id(0, 1000);
  std::uint64_t checked = 0, degenerate = 0, ignored = 0;
  for (int n = 0; n < 4000; ++n) {
    double x[4][3];
    for (auto& q : x)
      for (double& c : q) c = coord(rng);
    auto sub = [&](int i, int k) { return x[i][k] - x[0][k]; };
    const double volume = sub(1, 0) * (sub(2, 1) * sub(3, 2) - sub(2, 2) * sub(3, 1)) -
                          sub(1, 1) * (sub(2, 0) * sub(3, 2) - sub(2, 2) * sub(3, 0)) +
                          sub(1, 2) * (sub(2, 0) * sub(3, 1) - sub(2, 1) * sub(3, 0));
    if (volume == 0) continue;  // a flat cell has no inside
    std::array<std::uint32_t, 4> v{};
    do {
      for (auto& w : v) w = id(rng);
    } while (std::set<std::uint32_t>(v.begin(), v.end()).size() != 4);
    auto point = [&](std::uint32_t w) {
      const int k = int(std::find(v.begin(), v.end(), w) - v.begin());
      return P2{x[k][0], x[k][1]};
    };
    auto tri = [&](int f) { return Tri{v[kTetFaces[f][0]], v[kTetFaces[f][1]], v[kTetFaces[f][2]]}; };
    for (int pi = 0; pi <= 6; ++pi)
      for (int pj = 0; pj <= 6; ++pj) {
        const P2 p{0.5 * pi, 0.5 * pj};
        int hit[4];
        for (int f = 0; f < 4; ++f) {
          const Tri t = tri(f);
          hit[f] = triangleHit(t[0], point(t[0]), t[1], point(t[1]), t[2], point(t[2]), p, ignored);
        }
        const int backs = int(std::count(hit, hit + 4, 1));
        for (int f = 0; f < 4; ++f) {
          if (hit[f] != -1) continue;
          ASSERT_EQ(backs, 1) << "a tet's projection is covered once by its back faces";
          const int g = int(std::find(hit, hit + 4, 1) - hit);
          const Tri t = tri(f);
          const TetExit e = tetExit(v.data(), t[0], t[1], t[2], point, p);
          ASSERT_EQ(e.face, g) << "tet " << n << " p " << p.u << "," << p.v << " entered by face " << f;
          // (b, a, d) is the back face in its outward order, up to rotation.
          const Tri back = tri(g), exit{e.b, e.a, e.d};
          const int r = int(std::find(back.begin(), back.end(), exit[0]) - back.begin());
          ASSERT_LT(r, 3);
          EXPECT_EQ(exit[1], back[std::size_t((r + 1) % 3)]);
          EXPECT_EQ(exit[2], back[std::size_t((r + 2) % 3)]);
          ++checked;
          degenerate += e.degenerate;
        }
      }
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_GT(degenerate, 100u) << "the lattice puts rays on edges and vertices";
}

// An entry face that is not the cell's (a walk that lost its way) finds no exit.
TEST(TetExit, AFaceOfAnotherCellHasNoExit) {
  const std::uint32_t v[4] = {10, 11, 12, 13};
  auto point = [](std::uint32_t w) { return P2{double(w % 3), double(w % 2)}; };
  EXPECT_LT(tetExit(v, 10, 11, 99, point, P2{0.5, 0.25}).face, 0);
}

}  // namespace
}  // namespace umvr
