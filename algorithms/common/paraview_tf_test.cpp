// ParaView preset JSON: union of control points, RGB interpolation, opacity -> tau.
#include <gtest/gtest.h>

#include <cmath>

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
