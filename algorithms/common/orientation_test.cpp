#include "orientation.h"

#include <gtest/gtest.h>

#include "synthetic.h"

namespace umvr {
namespace {

// A sliver whose volume in plain double (tetVolume6) is -5.2e-18 while the exact volume·6
// is +7.8e-19 (found by a search in rational arithmetic).
const Vec3 kA{0.023487369280188686, 0.8415355745874389, 0.12128347177406729};
const Vec3 kB{0.84394325401706, 0.6735347694301688, 0.8361819512870103};
const Vec3 kC{0.9524113184548528, 0.5790764190210559, 0.7987472496091215};
const Vec3 kD{0.48411013251287305, 0.7255417069631398, 0.48305960855088514};

TEST(Orientation, SignsOfPlainTets) {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  EXPECT_EQ(orient3dSign(o, x, y, z), 1);
  EXPECT_EQ(orient3dSign(o, y, x, z), -1);
  EXPECT_EQ(orient3dSign(o, x, y, Vec3{0.3, 0.2, 0}), 0);
  // Tiny and huge coordinates keep their exact sign (no underflow or overflow of products).
  EXPECT_EQ(orient3dSign(o * 1e-150, x * 1e-150, y * 1e-150, z * 1e-150), 1);
  EXPECT_EQ(orient3dSign(o * 1e120, x * 1e120, z * 1e120, y * 1e120), -1);
}

TEST(Orientation, ExactWherePlainDoubleIsWrong) {
  ASSERT_LT(tetVolume6(kA, kB, kC, kD), 0.0) << "the sliver no longer shows the rounding error";
  EXPECT_EQ(orient3dSign(kA, kB, kC, kD), 1);
  EXPECT_EQ(orient3dSign(kA, kB, kD, kC), -1);
}

// finalizeMesh orients by the exact sign: the sliver is kept as given, and its mirror image
// is flipped to the exactly positive order.
TEST(Orientation, FinalizeMeshUsesTheExactSign) {
  Mesh m;
  m.points = {kA, kB, kC, kD};
  m.scalars = {0, 1, 2, 3};
  m.cells = {0, 1, 2, 3, 0, 1, 3, 2};
  finalizeMesh(m, "sliver");
  EXPECT_EQ(m.reorientedCells, 1u);
  EXPECT_EQ(m.zeroVolumeCells, 0u);
  EXPECT_EQ(cellVolumeSign(m, 0), 1);
  EXPECT_EQ(cellVolumeSign(m, 1), 1);
}

TEST(Orientation, HexSignAndFlatHex) {
  GridSpec s;
  s.nx = s.ny = s.nz = 1;
  s.split = GridSplit::Hex;
  Mesh m = makeGrid(s);
  EXPECT_EQ(cellVolumeSign(m, 0), 1);
  for (Vec3& p : m.points) p.z = 0;  // squash the hex into its bottom plane
  EXPECT_EQ(cellVolumeSign(m, 0), 0);
  finalizeMesh(m, "flat hex");
  EXPECT_EQ(m.zeroVolumeCells, 1u);
}

}  // namespace
}  // namespace umvr
