// The scene options: --azimuth/--elevation turn the default view, and `render --stats`
// records the view, the transfer function and the scalar array.
#include "scene.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace umvr {
namespace {

namespace fs = std::filesystem;

TEST(SceneView, AzimuthAndElevationTurnTheDefaultView) {
  const Mesh mesh = makeBuiltin("cube-2-tet5");
  SceneArgs a;
  a.size = "8x8";
  a.azimuthDeg = 90;
  View v = buildView(a, mesh);
  EXPECT_NEAR(v.dir.x, -1, 1e-12);
  EXPECT_NEAR(v.dir.z, 0, 1e-12);
  a.azimuthDeg = 0;
  a.elevationDeg = 90;
  v = buildView(a, mesh);
  EXPECT_NEAR(v.dir.y, -1, 1e-12);
  EXPECT_NEAR(v.up.z, -1, 1e-12);
}

TEST(RenderStats, RecordViewTransferFunctionAndScalar) {
  const fs::path dir = fs::temp_directory_path() / ("umvr_scene_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string stats = (dir / "s.json").string(), image = (dir / "x.exr").string();
  const std::string cmd = std::string("'") + UMVR_EXE +
                          "' render --algorithm vfray --mesh builtin:cube-2-tet5 --size 8x8 --azimuth 90 --tf gray "
                          "--stats '" + stats + "' --out '" + image + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(stats);
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& s = j.at("scene");
  EXPECT_NEAR(s["view"]["dir"][0].get<double>(), -1, 1e-12);
  EXPECT_EQ(s["view"]["projection"], "orthographic");
  EXPECT_EQ(s["view"]["azimuthDeg"], 90.0);
  EXPECT_GT(s["view"]["width"].get<double>(), 0);
  EXPECT_EQ(s["transferFunction"]["source"], "gray");
  EXPECT_EQ(s["transferFunction"]["points"].size(), 2u);
  EXPECT_TRUE(s.contains("scalar"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace umvr
