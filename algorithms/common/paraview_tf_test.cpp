// ParaView preset JSON: union of control points, RGB interpolation, opacity -> tau.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "data_files.h"
#include "error.h"
#include "paraview_tf.h"

namespace umvr {
namespace {

const char* kPreset = R"([{"ColorSpace": "RGB", "Name": "t", "NanColor": [1, 1, 0],
  "RGBPoints": [0, 0, 0, 1,  10, 1, 0, 0],
  "Points": [0, 0, 0.5, 0,  4, 0.5, 0.5, 0,  10, 1, 0.5, 0]}])";

TEST(ParaViewPreset, UnionOfPointsAndOpacityToTau) {
  const TransferFunction tf = parseParaViewPreset(kPreset, "t.json", 2.0);
  ASSERT_EQ(tf.points().size(), 3u);
  const TfPoint& mid = tf.points()[1];
  EXPECT_DOUBLE_EQ(mid.s, 4);
  EXPECT_NEAR(mid.r, 0.4, 1e-15);  // RGB interpolated at the opacity point
  EXPECT_NEAR(mid.b, 0.6, 1e-15);
  // A slab of one unit distance lets 1 - opacity through.
  EXPECT_NEAR(std::exp(-mid.tau * 2.0), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(tf.points()[0].tau, 0);
  EXPECT_NEAR(tf.points()[2].tau, -std::log(1e-6) / 2.0, 1e-6);  // opacity 1 is capped
}

// The interpolation at each point of the union, by binary search, against a scan of every
// piece (the loader's former, quadratic way) on presets with repeated x values (steps) and
// points outside the other array's range: the same transfer function, bit for bit.
TEST(ParaViewPreset, ManyPointsInterpolateAsAScanWould) {
  auto scan = [](const std::vector<double>& t, std::size_t c, double x) {
    const std::size_t n = t.size() / 4;
    if (x <= t[0]) return t[c];
    for (std::size_t k = 1; k < n; ++k) {
      const double x0 = t[(k - 1) * 4], x1 = t[k * 4];
      if (x <= x1) {
        const double w = x1 > x0 ? (x - x0) / (x1 - x0) : 1;
        return t[(k - 1) * 4 + c] * (1 - w) + t[k * 4 + c] * w;
      }
    }
    return t[(n - 1) * 4 + c];
  };
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> rgb, opacity;
    double x = -1;
    for (int i = 0; i < 500; ++i) {
      if (i == 0 || u(rng) > 0.2) x += u(rng);  // one in five repeats the previous x
      rgb.insert(rgb.end(), {x, u(rng), u(rng), u(rng)});
    }
    x = u(rng) * 10;
    for (int i = 0; i < 300 + trial; ++i) {
      if (i == 0 || u(rng) > 0.3) x += 2 * u(rng);
      opacity.insert(opacity.end(), {x, 0.9 * u(rng), 0.5, 0});
    }
    const TransferFunction tf =
        parseParaViewPreset(nlohmann::json{{{"RGBPoints", rgb}, {"Points", opacity}}}.dump(), "many.json", 1.5);
    for (const TfPoint& p : tf.points()) {
      ASSERT_EQ(p.r, scan(rgb, 1, p.s)) << p.s;
      ASSERT_EQ(p.g, scan(rgb, 2, p.s)) << p.s;
      ASSERT_EQ(p.b, scan(rgb, 3, p.s)) << p.s;
      ASSERT_EQ(p.tau, -std::log1p(-std::min(scan(opacity, 1, p.s), 1 - 1e-6)) / 1.5) << p.s;
    }
  }
}

TEST(ParaViewPreset, TheTestFileLoads) {
  const TransferFunction tf =
      loadParaViewPreset(sourceDir() + "/tests/data/paraview/blunt_density.json", 1.0);
  EXPECT_EQ(tf.points().size(), 4u);  // 0.2, 1.5, 2.6, 5.0
  EXPECT_DOUBLE_EQ(tf.points().front().s, 0.2);
  EXPECT_DOUBLE_EQ(tf.points().back().s, 5.0);
}

TEST(ParaViewPreset, ClearErrors) {
  auto message = [](const std::string& text, double d = 1) {
    try {
      parseParaViewPreset(text, "x.json", d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[{\"RGBPoints\": [0, 0, 0, 0]}]").find("no \"Points\""), std::string::npos);
  EXPECT_NE(message("{\"Points\": [0, 0, 0.5, 0]}").find("no \"RGBPoints\""), std::string::npos);
  EXPECT_NE(message("[{\"RGBPoints\": [0, 0, 0], \"Points\": [0, 0, 0.5, 0]}]").find("4-tuples"), std::string::npos);
  EXPECT_NE(message("[{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 0.2, 0.3, 0]}]").find("midpoint 0.5"),
            std::string::npos);
  EXPECT_NE(message("[{\"RGBPoints\": [1, 0, 0, 0, 0, 1, 1, 1], \"Points\": [0, 0, 0.5, 0]}]").find("must not decrease"),
            std::string::npos);
  EXPECT_NE(message("[{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 1.5, 0.5, 0]}]").find("[0, 1]"), std::string::npos);
  EXPECT_NE(message("not json").find("x.json"), std::string::npos);
  EXPECT_NE(message(kPreset, 0).find("--tf-unit-distance"), std::string::npos);
}

}  // namespace
}  // namespace umvr
