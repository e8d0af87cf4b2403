// A folded mesh: one interior vertex of a grid moved through the faces around it, so that some
// of its cells lie on the same side of the face they share (the combustor has such cells).
// Nothing there is right or wrong, but the three walks of the same design must agree: VF-Ray,
// ME-Ray and EME-Ray enter each cell through the previous exit reversed, so they draw the same
// image with no ray lost. Until ME-Ray and EME-Ray did (revision 3) they entered through the
// cell's own outward face, which across a fold is the other orientation: on this scene 225 of
// 4,096 pixels differed from VF-Ray's (up to 0.12) and were counted unresolved.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/registry.h"
#include "../datasets/validate.h"

namespace umvr {
namespace {

// 4 x 4 x 4 unit cubes, 6 tets each around the main diagonal; vertex (2, 2, 2) moved by
// (1.4, 0.3, 0.2), through the faces of some of its cells.
Mesh foldedGrid() {
  constexpr int n = 4;
  Mesh mesh;
  mesh.cellType = CellType::Tet;
  auto id = [](int i, int j, int k) { return std::uint32_t((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 p{double(i), double(j), double(k)};
        if (i == 2 && j == 2 && k == 2) p = {p.x + 1.4, p.y + 0.3, p.z + 0.2};
        mesh.points.push_back(p);
        mesh.scalars.push_back(std::sin(p.x) + std::cos(1.3 * p.y) + 0.5 * p.z);
      }
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& order : orders) {
          int c[3] = {0, 0, 0};
          mesh.cells.push_back(id(i, j, k));
          for (const int axis : order) {
            c[axis] = 1;
            mesh.cells.push_back(id(i + c[0], j + c[1], k + c[2]));
          }
        }
  finalizeMesh(mesh, "folded grid (test)");
  return mesh;
}

TEST(FoldedMesh, VfRayMeRayAndEmeRayDrawTheSameImage) {
  const Mesh mesh = foldedGrid();
  ASSERT_GT(validateMesh(mesh).foldedFaces, 0u) << "the moved vertex must fold the mesh";
  const View view = fitView(mesh, {0, 0, -1}, {0, 1, 0}, 64, 64);
  const auto [lo, hi] = mesh.scalarRange();
  const Integrator integrator(IntegratorKind::Exact, TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal()));
  auto draw = [&](const char* key, FrameStats& stats) {
    CountingResource memory;
    auto r = createRenderer(key, Options{});
    r->prepare(mesh, memory);
    Image image(64, 64);
    r->render(view, integrator, image, stats);
    return image;
  };
  FrameStats vfStats;
  const Image vf = draw("vfray", vfStats);
  EXPECT_GT(vfStats.rays, 0u);
  for (const char* key : {"meray", "emeray"}) {
    FrameStats stats;
    const Image other = draw(key, stats);
    EXPECT_EQ(stats.unresolvedPixels, 0u) << key;
    EXPECT_EQ(stats.cellSteps, vfStats.cellSteps) << key;
    const double diff = maxAbsDifference(vf, other);
    std::printf("%s against vfray: max difference %.3g\n", key, diff);
    EXPECT_EQ(diff, 0.0) << key;
  }
}

}  // namespace
}  // namespace umvr
