// cellFootprint against an independent test: a pixel is in the footprint exactly when its
// ray's origin, mapped back to the world plane, lies in the cell's projection.
#include <gtest/gtest.h>

#include <cmath>

#include "footprint.h"

namespace umvr {
namespace {

Mesh unitTetAndCube() {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.scalars.assign(m.points.size(), 0.0);
  m.cells = {0, 1, 2, 3};
  return m;
}

TEST(Footprint, TetSeenAlongZIsItsBaseTriangle) {
  const Mesh m = unitTetAndCube();
  const View view = fitView(m, {0, 0, -1}, {0, 1, 0}, 64, 64);
  const Camera camera(view);
  const std::vector<std::uint8_t> mask = cellFootprint(m, view, {0});
  std::size_t in = 0, mismatches = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const Vec3 o = camera.rayOrigin(i, j);
      const bool expected = o.x >= 0 && o.y >= 0 && o.x + o.y <= 1;
      const bool got = mask[std::size_t(j) * 64 + std::size_t(i)] != 0;
      // Centres within rounding of an edge may go either way.
      const bool nearEdge = std::abs(o.x) < 1e-9 || std::abs(o.y) < 1e-9 || std::abs(o.x + o.y - 1) < 1e-9;
      if (got != expected && !nearEdge) ++mismatches;
      in += got;
    }
  EXPECT_EQ(mismatches, 0u);
  // The triangle is half of the unit square, which fills ~1/1.1² of the fitted image.
  EXPECT_GT(in, 64u * 64u / 3u);
  EXPECT_LT(in, 64u * 64u / 2u);
}

TEST(Footprint, NoCellsNoPixelsAndAnEdgeOnCellCoversNone) {
  Mesh m = unitTetAndCube();
  const View view = fitView(m, {0, 0, -1}, {0, 1, 0}, 16, 16);
  for (const std::uint8_t v : cellFootprint(m, view, {})) EXPECT_EQ(v, 0);
  // Flatten the tet into the plane x = 0 and look along x: it projects to a segment.
  m.points[1] = {0, 0.5, 0.5};
  const View side = fitView(m, {-1, 0, 0}, {0, 0, 1}, 16, 16);
  std::size_t in = 0;
  for (const std::uint8_t v : cellFootprint(m, side, {0})) in += v;
  EXPECT_GT(in, 0u);
  EXPECT_LT(in, 16u * 16u / 2u);  // a projected triangle, not the whole image
  m.points = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}};  // all four in x = 0
  std::size_t flat = 0;
  for (const std::uint8_t v : cellFootprint(m, fitView(m, {0, 0, -1}, {0, 1, 0}, 16, 16), {0})) flat += v;
  EXPECT_EQ(flat, 0u);  // seen edge-on from z, the flat cell is a segment: no pixel centre
}

}  // namespace
}  // namespace umvr
