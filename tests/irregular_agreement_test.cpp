// Every robust algorithm agrees with the reference within 1e-6 on the irregular scenes
// (zero-volume cells, slivers, unwelded seams; common/irregular_scenes.h), with no unresolved
// pixel; Bunyk, whose faults are its paper's, must finish without NaN and has its wrong
// pixels printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "common/error.h"
#include "common/irregular_scenes.h"
#include "common/mesh_io.h"
#include "common/registry.h"
#include "common/synthetic.h"
#include "reference/compare.h"
#include "reference_agreement.h"

namespace umvr {
namespace {

class IrregularScenes : public ::testing::TestWithParam<std::string> {};

// The irregular scenes and two small unstructured TetGen meshes (tests/data/unstructured,
// made by `umvr-gen --shape torus --tets 400 --quality none --scalar gaussians` (slivers kept)
// and `umvr-gen --shape hollow-sphere --tets 400 --scalar noise`), each seen obliquely.
std::vector<HardScene> scenes() {
  std::vector<HardScene> all = irregularScenes(32);
  const char* source = std::getenv("UMVR_SOURCE_DIR");
  if (!source) return all;
  for (const char* name : {"torus-slivers", "hollow-sphere"}) {
    Mesh mesh = loadMesh(std::string(source) + "/tests/data/unstructured/" + name + ".off");
    const View view = fitView(mesh, {-0.31, -0.47, -0.83}, {0, 1, 0}, 32, 32);
    const auto [lo, hi] = mesh.scalarRange();
    TransferFunction tf = TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal());
    all.push_back({std::string("tetgen-") + name, "unstructured TetGen mesh", std::move(mesh), view, std::move(tf), false});
  }
  return all;
}

TEST(IrregularSceneList, HasTheTetGenMeshes) {
  ASSERT_NE(std::getenv("UMVR_SOURCE_DIR"), nullptr) << "ctest sets UMVR_SOURCE_DIR";
  EXPECT_EQ(scenes().size(), irregularScenes(32).size() + 2);
}

TEST_P(IrregularScenes, AgreeWithTheReference) {
  const std::string key = GetParam();
  const Capabilities caps = createRenderer(key, Options{})->capabilities();
  for (const HardScene& scene : scenes())
    if (scene.mesh.cellType != CellType::Hex || caps.hexes) checkAgainstReference(key, Options{}, scene);
}

// Every algorithm with its default options, and VF-Ray and Bunyk in their other precision.
std::vector<std::pair<std::string, std::string>> precisionVariants() {
  std::vector<std::pair<std::string, std::string>> variants;
  for (const auto& a : algorithms()) variants.emplace_back(a.key, "");
  variants.emplace_back("vfray", "precision=float");
  variants.emplace_back("bunyk", "precision=double");
  return variants;
}

// Colours up to kMaxColour and any finite tau give no NaN pixel (colours near 1e308 gave
// NaN in all six algorithms; the transfer function now refuses them), in every precision.
TEST(ExtremeTransferFunctions, NoNanInAnyAlgorithmOrPrecision) {
  const Mesh mesh = makeShape("tunnel", 4, GridSplit::Tet5);
  const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 24, 24);
  EXPECT_THROW(TransferFunction({{0, 1e308, 1e308, 1e308, 1}, {1, 1e308, 1e308, 1e308, 2}}), InputError);
  for (const auto& [key, option] : precisionVariants()) {
    for (double tau : {1e-300, 1.0, 1e300, 1.7e308}) {
      const double c = kMaxColour;
      const TransferFunction tf({{0, c, c, c, tau}, {1, c, 0, c, tau}});
      CountingResource memory;
      auto r = createRenderer(key, option.empty() ? Options{} : Options::parse({option}));
      r->prepare(mesh, memory);
      Image image(24, 24);
      FrameStats stats;
      r->render(view, Integrator(IntegratorKind::Exact, tf), image, stats);
      EXPECT_EQ(image.nanPixels(), 0u) << key << " " << option << " tau " << tau;
      EXPECT_GT(stats.rays, 0u);
    }
  }
}

// Single precision refuses depths it cannot hold (a mesh scaled by 1e-150 or 1e120 rendered
// blank) with a message naming the option, and renders the same mesh at unit scale.
TEST(FloatPrecision, RefusesDepthsOutsideItsRange) {
  for (const auto& [key, option] : std::vector<std::pair<std::string, std::string>>{{"vfray", "precision=float"},
                                                                                    {"bunyk", "precision=float"}}) {
    for (double scale : {1.0, 1e-150, 1e120}) {
      Mesh mesh = makeShape("cube", 3, GridSplit::Tet5);
      transformMesh(mesh, scale, {0, 0, 0});
      const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 16, 16);
      const auto [lo, hi] = mesh.scalarRange();
      const Integrator integ(IntegratorKind::Exact, TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal()));
      CountingResource memory;
      auto r = createRenderer(key, Options::parse({option}));
      r->prepare(mesh, memory);
      Image image(16, 16);
      FrameStats stats;
      if (scale == 1.0) {
        r->render(view, integ, image, stats);
        EXPECT_GT(stats.rays, 0u) << key;
        continue;
      }
      try {
        r->render(view, integ, image, stats);
        ADD_FAILURE() << key << " rendered a mesh scaled by " << scale << " in single precision";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("precision=float"), std::string::npos) << e.what();
      }
    }
  }
}

// Every algorithm in each of its precisions renders a mesh scaled by 1e-150 or 1e120 (tau
// scaled with it, so the optical depths stay) as the reference does, or, in single
// precision, refuses it naming the option: never a blank or NaN image.
TEST(ExtremeScales, EveryAlgorithmAndPrecisionRendersOrRefuses) {
  const auto variants = precisionVariants();
  for (double scale : {1e-150, 1e120}) {
    Mesh mesh = makeShape("cavity", 4, GridSplit::Tet5);
    transformMesh(mesh, scale, {0, 0, 0});
    const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 20, 20);
    const auto [lo, hi] = mesh.scalarRange();
    TransferFunction tf = TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal());
    const HardScene scene{std::string("cavity scaled by ") + (scale < 1 ? "1e-150" : "1e120"), "extreme scale",
                          std::move(mesh), view, std::move(tf), false};
    for (const auto& [key, option] : variants) {
      const std::string what = key + " " + option + " on " + scene.name;
      const bool single = option == "precision=float" || (key == "bunyk" && option.empty());
      Agreement a;
      try {
        a = checkAgainstReference(key, option.empty() ? Options{} : Options::parse({option}), scene);
      } catch (const InputError& e) {
        EXPECT_TRUE(single) << what << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find("precision=float"), std::string::npos) << e.what();
        continue;
      }
      EXPECT_FALSE(single) << what << " rendered in single precision";
      float alpha = 0;
      for (std::size_t i = 3; i < a.referenceImage.data().size(); i += 4)
        alpha = std::max(alpha, a.referenceImage.data()[i]);
      EXPECT_GT(alpha, 0.5f) << "the reference image of the scaled mesh must not be clear";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, IrregularScenes, ::testing::ValuesIn(algorithmKeys(false)),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace umvr
