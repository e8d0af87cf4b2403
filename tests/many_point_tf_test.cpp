// A transfer function of 200,001 control points renders, in every algorithm, the image of the
// small function it samples: its points on the small one's pieces, most of them outside the
// data range (where both are clamped), so that each ray still crosses only a few thousand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "common/registry.h"
#include "common/synthetic.h"

namespace umvr {
namespace {

class ManyPointTransferFunction : public ::testing::TestWithParam<std::string> {};

// 1,000 points below the data range, 2,001 across it (the small function's own points among
// them) and the rest above it.
TransferFunction manyPointsOf(const TransferFunction& small, double lo, double hi, int total) {
  std::vector<TfPoint> points;
  auto add = [&](double s) {
    const TfSample v = small(s);
    points.push_back({s, v.r, v.g, v.b, v.tau});
  };
  for (int i = 0; i < 1000; ++i) add(lo - 1 + i * 1e-3);
  const auto& corners = small.points();
  for (std::size_t c = 0; c + 1 < corners.size(); ++c)
    for (int i = 0; i < 1000; ++i) add(corners[c].s + (corners[c + 1].s - corners[c].s) * i / 1000.0);
  add(hi);
  for (int i = int(points.size()); i < total; ++i) add(hi + (i + 1) * 1e-4);
  return TransferFunction(std::move(points));
}

TEST_P(ManyPointTransferFunction, RendersTheImageOfTheSmallFunction) {
  const Mesh mesh = makeShape("cavity", 4, GridSplit::Tet5);
  const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 24, 24);
  const auto [lo, hi] = mesh.scalarRange();
  const double tau = 4 / mesh.bounds().diagonal();
  const TransferFunction small({{lo, 0.2, 0.8, 0.5, 0.1 * tau}, {0.5 * (lo + hi), 1, 0.3, 0.1, 2 * tau},
                                {hi, 0.1, 0.1, 0.9, 0.5 * tau}});
  const TransferFunction many = manyPointsOf(small, lo, hi, 200001);
  ASSERT_EQ(many.points().size(), 200001u);
  Image a(24, 24), b(24, 24);
  for (auto [tf, image] : {std::pair{&small, &a}, std::pair{&many, &b}}) {
    CountingResource memory;
    auto r = createRenderer(GetParam(), Options{});
    r->prepare(mesh, memory);
    FrameStats stats;
    r->render(view, Integrator(IntegratorKind::Exact, *tf), *image, stats);
    EXPECT_GT(stats.rays, 0u);
  }
  // The images are float: the double pixels' differences (integrator_test bounds them by
  // 1e-12) may show as one rounding of values below 1.
  const double diff = maxAbsDifference(a, b);
  std::printf("%s: max abs difference %.3g\n", GetParam().c_str(), diff);
  EXPECT_LE(diff, 6e-8);
  EXPECT_EQ(b.nanPixels(), 0u);
  float alpha = 0;
  for (std::size_t i = 3; i < b.data().size(); i += 4) alpha = std::max(alpha, b.data()[i]);
  EXPECT_GT(alpha, 0.5f) << "the scene must not be clear";
}

INSTANTIATE_TEST_SUITE_P(Registry, ManyPointTransferFunction, ::testing::ValuesIn(algorithmKeys()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace umvr
