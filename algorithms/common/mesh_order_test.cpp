#include "mesh_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <random>

#include "error.h"
#include "synthetic.h"

namespace umvr {
namespace {

// Every point of the 2^bits cube gets its own index, and consecutive indices are neighbours
// on the lattice: the defining property of a Hilbert curve (a Morton order jumps).
TEST(MeshOrder, HilbertIndexVisitsEveryPointByUnitSteps) {
  for (int bits = 1; bits <= 3; ++bits) {
    const std::uint32_t n = 1u << bits;
    std::vector<int> at(std::size_t(n) * n * n, -1);
    for (std::uint32_t x = 0; x < n; ++x)
      for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t z = 0; z < n; ++z) {
          const std::uint64_t h = hilbertIndex(x, y, z, bits);
          ASSERT_LT(h, at.size());
          ASSERT_EQ(at[h], -1) << "index " << h << " given twice";
          at[h] = int((x * n + y) * n + z);
        }
    for (std::size_t h = 1; h < at.size(); ++h) {
      const int a = at[h - 1], b = at[h];
      const int d = std::abs(a / int(n * n) - b / int(n * n)) + std::abs(a / int(n) % int(n) - b / int(n) % int(n)) +
                    std::abs(a % int(n) - b % int(n));
      EXPECT_EQ(d, 1) << "bits " << bits << ", step " << h;
    }
  }
}

// A grid whose vertex and cell ids are shuffled, as a mesh generator may leave them.
Mesh shuffledGrid(GridSplit split) {
  Mesh m = makeShape("tunnel", 6, split);
  std::mt19937 rng(7);
  std::vector<std::uint32_t> perm(m.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  Mesh s = m;
  for (std::size_t v = 0; v < perm.size(); ++v) s.points[perm[v]] = m.points[v], s.scalars[perm[v]] = m.scalars[v];
  for (auto& v : s.cells) v = perm[v];
  std::vector<std::uint32_t> cellPerm(m.cellCount());
  std::iota(cellPerm.begin(), cellPerm.end(), 0u);
  std::shuffle(cellPerm.begin(), cellPerm.end(), rng);
  const std::size_t k = std::size_t(m.stride());
  std::vector<std::uint32_t> cells(s.cells.size());
  for (std::size_t c = 0; c < cellPerm.size(); ++c)
    std::copy_n(s.cells.begin() + std::ptrdiff_t(c * k), k, cells.begin() + std::ptrdiff_t(cellPerm[c] * k));
  s.cells = cells;
  return s;
}

// Mean over cells of the spread of their vertex ids: small when a cell's vertices are close
// in memory.
double meanIdSpread(const Mesh& m) {
  double sum = 0;
  for (std::size_t c = 0; c < m.cellCount(); ++c) {
    const auto [lo, hi] = std::minmax_element(m.cell(c), m.cell(c) + m.stride());
    sum += double(*hi - *lo);
  }
  return sum / double(m.cellCount());
}

void expectRelabelling(const Mesh& before, const Mesh& after, const MeshRenumbering& r) {
  ASSERT_EQ(after.points.size(), before.points.size());
  ASSERT_EQ(after.cells.size(), before.cells.size());
  // The vertex map is a permutation that carries each position and scalar along.
  std::vector<bool> hit(before.points.size(), false);
  for (std::size_t v = 0; v < before.points.size(); ++v) {
    const std::uint32_t n = r.newVertexOfOld[v];
    ASSERT_LT(n, hit.size());
    EXPECT_FALSE(hit[n]);
    hit[n] = true;
    EXPECT_EQ(after.points[n], before.points[v]);
    EXPECT_EQ(after.scalars[n], before.scalars[v]);
  }
  // The cell map is a permutation, and each cell is its old self relabelled, corners in order.
  std::vector<bool> seen(before.cellCount(), false);
  for (std::size_t c = 0; c < after.cellCount(); ++c) {
    const std::uint32_t old = r.oldCellOfNew[c];
    ASSERT_LT(old, seen.size());
    EXPECT_FALSE(seen[old]);
    seen[old] = true;
    for (int k = 0; k < after.stride(); ++k) EXPECT_EQ(after.cell(c)[k], r.newVertexOfOld[before.cell(old)[k]]);
  }
}

// A renumbered copy of `before`, checked to be a relabelling of it.
Mesh renumberedCopy(const Mesh& before, MeshRenumbering& r) {
  Mesh after = before;
  r = renumberAlongHilbert(after);
  expectRelabelling(before, after, r);
  return after;
}

TEST(MeshOrder, RenumberingIsARelabellingThatBringsCellVerticesTogether) {
  const Mesh before = shuffledGrid(GridSplit::Tet5);
  MeshRenumbering r;
  const Mesh after = renumberedCopy(before, r);
  EXPECT_EQ(after.zeroVolumeCells, before.zeroVolumeCells);
  for (std::size_t c = 0; c < after.cellCount(); ++c) EXPECT_GT(cellVolume(after, c), 0) << c;
  EXPECT_LT(meanIdSpread(after), 0.25 * meanIdSpread(before));
}

// Hex meshes keep their vertex ids (a quad's smallest id picks its diagonal); cells move.
TEST(MeshOrder, HexMeshesKeepTheirVertexIds) {
  const Mesh before = shuffledGrid(GridSplit::Hex);
  MeshRenumbering r;
  const Mesh after = renumberedCopy(before, r);
  EXPECT_EQ(after.points, before.points);
  for (std::size_t v = 0; v < r.newVertexOfOld.size(); ++v) EXPECT_EQ(r.newVertexOfOld[v], v);
  EXPECT_FALSE(std::is_sorted(r.oldCellOfNew.begin(), r.oldCellOfNew.end()));
}

TEST(MeshOrder, ParsesTheOption) {
  EXPECT_EQ(parseMeshOrder("input"), MeshOrder::Input);
  EXPECT_EQ(parseMeshOrder("hilbert"), MeshOrder::Hilbert);
  try {
    parseMeshOrder("morton");
    FAIL() << "accepted morton";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--mesh-order"), std::string::npos) << e.what();
  }
  Mesh m = makeShape("cube", 2, GridSplit::Tet5);
  const Mesh same = m;
  applyMeshOrder(m, MeshOrder::Input);
  EXPECT_EQ(m.cells, same.cells);
  EXPECT_EQ(m.points, same.points);
}

}  // namespace
}  // namespace umvr
