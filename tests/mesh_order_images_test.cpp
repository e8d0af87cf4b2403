// Renumbering the mesh along a Hilbert curve (mesh_order.h) is a relabelling: every algorithm
// must draw the same picture from it. Ids only decide ties (perturbed predicates, the
// ascending-id vertex order of face parameters), so on a scene
// without exact ties the images agree to the last bits of the float image.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/mesh_order.h"
#include "common/registry.h"
#include "common/synthetic.h"

namespace umvr {
namespace {

class MeshOrderImages : public ::testing::TestWithParam<std::string> {};

Image renderWith(const std::string& key, const std::vector<std::string>& options, const Mesh& mesh, const View& view,
                 FrameStats& stats) {
  CountingResource memory;
  auto r = createRenderer(key, Options::parse(options));
  r->prepare(mesh, memory);
  Image image(view.imageWidth, view.imageHeight);
  r->render(view, Integrator(IntegratorKind::Psi1024, TransferFunction::preset("default", 0, 1, 2)), image, stats);
  return image;
}

TEST_P(MeshOrderImages, HilbertOrderDrawsTheSameImage) {
  // An oblique view, so that no pixel centre lies on a projected grid edge.
  const Mesh input = makeShape("tunnel", 6, GridSplit::Tet5);
  Mesh hilbert = input;
  renumberAlongHilbert(hilbert);
  ASSERT_NE(hilbert.cells, input.cells);
  const View view = fitView(input, {-0.31, -0.42, -1}, {0, 1, 0}, 40, 40);
  // Bunyk's per-frame planes are float by default: another vertex order rounds them
  // differently (a few float ulps of the depths); in double it agrees like the others.
  const bool isFloat = GetParam() == "bunyk";
  for (const bool inDouble : {false, true}) {
    if (inDouble && !isFloat) continue;
    const std::vector<std::string> options = inDouble ? std::vector<std::string>{"precision=double"} : std::vector<std::string>{};
    FrameStats a, b;
    const Image before = renderWith(GetParam(), options, input, view, a);
    const Image after = renderWith(GetParam(), options, hilbert, view, b);
    EXPECT_GT(a.cellSteps, 0u);
    EXPECT_EQ(a.cellSteps, b.cellSteps);
    EXPECT_EQ(a.unresolvedPixels, b.unresolvedPixels);
    const double diff = maxAbsDifference(before, after);
    std::printf("%s%s: max difference %.3g\n", GetParam().c_str(), inDouble ? " precision=double" : "", diff);
    EXPECT_LE(diff, isFloat && !inDouble ? 1e-5 : 1e-7) << (inDouble ? "precision=double" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, MeshOrderImages, ::testing::ValuesIn(algorithmKeys()), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace umvr
