#include "vtk_peer.h"

#include <gtest/gtest.h>

#include <iostream>

#include "common/error.h"
#include "harness/footprint.h"
#include "harness/scene.h"

namespace umvr {
namespace {

// A transfer function so opaque that every ray through a cell reaches alpha >= 1/255 (the
// Bunyk mapper keeps 8 bits) except within ~1e-6 of the silhouette.
TransferFunction opaque(const Mesh& mesh) {
  const auto [lo, hi] = mesh.scalarRange();
  const double tau = 2e4 / mesh.bounds().diagonal();
  return TransferFunction({{lo, 1, 1, 1, tau}, {hi, 1, 1, 1, tau}});
}

struct Footprints {
  std::size_t covered = 0, mismatched = 0, mismatchedShifted = 0, outsideBand = 0;
};

// Compare the peer's covered pixels with our footprint of every cell, and with the footprint
// of the same view moved half a pixel (what a camera off by half a pixel would give).
Footprints compare(PeerKind kind, const Mesh& mesh, const View& view) {
  VtkPeer peer(kind, mesh, view, opaque(mesh));
  peer.renderFrame();
  const Image image = peer.image();
  std::vector<std::uint64_t> all(mesh.cellCount());
  for (std::size_t c = 0; c < all.size(); ++c) all[c] = c;
  const std::vector<std::uint8_t> ours = cellFootprint(mesh, view, all);
  View shifted = view;
  const Camera camera(view);
  shifted.center = view.center + camera.right() * (0.5 / camera.pixelsPerUnit());
  const std::vector<std::uint8_t> off = cellFootprint(mesh, shifted, all);
  const int w = view.imageWidth, h = view.imageHeight;
  Footprints f;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(w) + std::size_t(i);
      const bool covered = image.pixel(i, j)[3] > 0;
      f.covered += covered;
      f.mismatchedShifted += covered != bool(off[k]);
      if (covered == bool(ours[k])) continue;
      ++f.mismatched;
      // A pixel within two of one whose footprint differs lies on the silhouette band.
      bool band = false;
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int ii = i + di, jj = j + dj;
          if (ii >= 0 && jj >= 0 && ii < w && jj < h && bool(ours[std::size_t(jj) * std::size_t(w) + std::size_t(ii)]) != bool(ours[k]))
            band = true;
        }
      f.outsideBand += !band;
    }
  }
  return f;
}

View obliqueView(const Mesh& mesh) {
  View view = fitView(mesh, normalize(Vec3{1, -2, -3}), Vec3{0.2, 1, 0}, 160, 112);
  view.center = view.center + Vec3{0.013, -0.021, 0.004};
  return view;
}

// The Bunyk ray caster tests each pixel's sample point exactly against the boundary faces:
// its footprint is ours pixel for pixel, and a half-pixel camera error would show.
TEST(VtkPeer, BunykFootprintIsOurs) {
  const Mesh mesh = makeBuiltin("ushape-6-tet5");
  const Footprints f = compare(PeerKind::Bunyk, mesh, obliqueView(mesh));
  EXPECT_GT(f.covered, 3000u);
  EXPECT_LE(f.mismatched, 2u) << "covered " << f.covered;
  std::cerr << "vtk-bunyk: covered " << f.covered << ", mismatched " << f.mismatched << ", half a pixel off "
            << f.mismatchedShifted << "\n";
  EXPECT_GT(f.mismatchedShifted, 40u);
}

// ZSweep truncates projected vertices to whole pixels (ProjectAndSortVertices), so its edge
// moves by up to 1.5 of our pixels: differences on a two-pixel silhouette band, and a few
// pixels it drops elsewhere (measured: 203 of 5404 differ, 1 outside the band).
TEST(VtkPeer, ZSweepFootprintDiffersOnlyOnTheSilhouette) {
  const Mesh mesh = makeBuiltin("ushape-6-tet5");
  const Footprints f = compare(PeerKind::ZSweep, mesh, obliqueView(mesh));
  EXPECT_GT(f.covered, 3000u);
  EXPECT_LE(f.outsideBand, f.covered / 1000) << "mismatched " << f.mismatched;
  EXPECT_LE(f.mismatched, f.covered / 20);
  std::cerr << "vtk-zsweep: covered " << f.covered << ", mismatched " << f.mismatched << " (outside the band "
            << f.outsideBand << ")\n";
}

TEST(VtkPeer, NamesAndHexMeshes) {
  EXPECT_EQ(parsePeer("vtk-bunyk"), PeerKind::Bunyk);
  EXPECT_EQ(parsePeer("vtk-zsweep"), PeerKind::ZSweep);
  EXPECT_FALSE(parsePeer("bunyk"));
  const Mesh hex = makeBuiltin("cube-3-hex");
  EXPECT_THROW(VtkPeer(PeerKind::Bunyk, hex, fitView(hex, {0, 0, -1}, {0, 1, 0}, 8, 8), opaque(hex)), InputError);
}

}  // namespace
}  // namespace umvr
