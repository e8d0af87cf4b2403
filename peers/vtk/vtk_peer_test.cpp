#include "vtk_peer.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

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

// `umvr run --algorithm vtk-bunyk` hands over to umvr-vtk-peer and gets the run contract's
// result (the test itself runs under xvfb-run, so DISPLAY is set and no second X starts).
TEST(VtkPeer, UmvrRunDispatchesToThePeer) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("umvr-peer-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "r.json").string(), image = (dir / "r.pfm").string();
  const std::string cmd = std::string(UMVR_EXE) + " run --algorithm vtk-bunyk --mesh builtin:cube-4-tet5 --size 40x30" +
                          " --repeat 2 --out " + out + " --image " + image + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(out);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["algorithm"], "vtk-bunyk");
  EXPECT_EQ(j["integrator"], "vtk-linear");
  EXPECT_EQ(j["renderSeconds"]["all"].size(), 2u);
  EXPECT_EQ(j["view"]["imageWidth"], 40);
  EXPECT_GT(j["selfPeakRssBytes"].get<double>(), 0);
  const Image img = Image::read(image);
  EXPECT_EQ(img.width(), 40);
  // A bad option is refused before any output is written.
  const std::string bad = std::string(UMVR_EXE) + " run --algorithm vtk-bunyk --mesh builtin:cube-4-tet5 --threads 2 --out " +
                          (dir / "bad.json").string() + " 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace umvr
