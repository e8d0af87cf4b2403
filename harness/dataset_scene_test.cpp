// --mesh NAME: a dataset of the manifest, built on demand, with its transfer function and
// view as defaults; a clear error when its raw files are missing or the name is unknown.
#include "dataset_scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../algorithms/common/error.h"
#include "../datasets/manifest.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

class DatasetName : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("umvr_dataset_name_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "tf");
    std::ofstream(root_ / "tf" / "toy.tf") << "0 1 1 1 1\n1 1 1 1 1\n";
    // A generated dataset (no raw files) and one whose raw file exists nowhere.
    std::ofstream(root_ / "manifest.json") << R"({"datasets": [
      {"name": "toy", "conversion": {"kind": "delta-standin"}, "standin": {"dims": [4, 4, 4]},
       "view": {"dir": [1, 0, 0], "up": [0, 0, 1]}, "tf": "tf/toy.tf"},
      {"name": "far", "sources": [{"path": "nowhere/far.bin", "sha256": "00", "url": "https://example.org/far.bin"}],
       "conversion": {"kind": "plot3d"}, "standin": {"dims": [2, 2, 2]}}]})";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string manifest() const { return (root_ / "manifest.json").string(); }
  fs::path root_;
};

TEST_F(DatasetName, BuildsOnDemandWithTheDatasetsDefaults) {
  SceneArgs a;
  a.mesh = "toy";
  resolveDatasetName(a, manifest());
  EXPECT_EQ(fs::path(a.mesh), root_ / "data" / "toy.vtk");
  EXPECT_TRUE(fs::exists(a.mesh));
  EXPECT_EQ(fs::path(a.tf), root_ / "tf" / "toy.tf");
  EXPECT_EQ(a.dir, "1,0,0");
  EXPECT_EQ(a.up, "0,0,1");
  EXPECT_TRUE(fs::exists(root_ / "data" / "index.json"));
}

TEST_F(DatasetName, TheUsersOptionsWin) {
  SceneArgs a;
  a.mesh = "toy";
  a.tf = "gray";
  a.dir = "0,1,0";
  resolveDatasetName(a, manifest());
  EXPECT_EQ(a.tf, "gray");
  EXPECT_EQ(a.dir, "0,1,0");
  EXPECT_EQ(a.up, "");  // the dataset's up belongs to its dir
}

TEST_F(DatasetName, FilesAndBuiltinsAreLeftAlone) {
  SceneArgs a;
  a.mesh = "builtin:default";
  resolveDatasetName(a, manifest());
  EXPECT_EQ(a.mesh, "builtin:default");
  a.mesh = "some/file.vtk";
  resolveDatasetName(a, manifest());
  EXPECT_EQ(a.mesh, "some/file.vtk");
}

TEST_F(DatasetName, MissingRawDataSaysHowToGetIt) {
  SceneArgs a;
  a.mesh = "far";
  try {
    resolveDatasetName(a, manifest());
    FAIL() << "no raw data, no dataset";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--mesh far"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "data" / "far.vtk"));
  EXPECT_FALSE(fs::exists(root_ / "data" / "far-standin.vtk"));
}

// Built from the real data in a shell with $UMVR_DATA_DIR, used from one without it: the
// build is kept (its raw files passed their sha256 then), not replaced by a failure or a stand-in.
TEST_F(DatasetName, ARealBuildIsUsedWhenItsRawFilesAreOutOfReach) {
  SceneArgs toy;
  toy.mesh = "toy";
  resolveDatasetName(toy, manifest());  // any mesh will do as "far"'s built file
  fs::copy_file(toy.mesh, root_ / "data" / "far.vtk");
  const fs::path indexPath = root_ / "data" / "index.json";
  nlohmann::json index = nlohmann::json::parse(std::ifstream(indexPath));
  const DatasetRecipe far = loadManifest(manifest()).at(1);
  auto record = [&](int converterVersion) {
    index["far"] = {{"file", "far.vtk"}, {"label", "far"}, {"standin", false}, {"scalar", "s"},
                    {"recipe", {{"converterVersion", converterVersion}, {"entry", far.entry}, {"sources", {"00"}}}}};
    std::ofstream(indexPath) << index.dump(2);
  };
  record(kConverterVersion);
  SceneArgs a;
  a.mesh = "far";
  resolveDatasetName(a, manifest());
  EXPECT_EQ(fs::path(a.mesh), root_ / "data" / "far.vtk");
  EXPECT_FALSE(fs::exists(root_ / "data" / "far-standin.vtk"));
  // Made by another converter version: stale, and without the raw files it cannot be redone.
  record(kConverterVersion - 1);
  a.mesh = "far";
  EXPECT_THROW(resolveDatasetName(a, manifest()), InputError);
}

TEST(RelativeToCurrentDirectory, OnlyPathsUnderItBecomeRelative) {
  const std::filesystem::path here = std::filesystem::current_path();
  EXPECT_EQ(relativeToCurrentDirectory((here / "datasets" / "data" / "blunt.vtk").string()),
            (std::filesystem::path("datasets") / "data" / "blunt.vtk").string());
  EXPECT_EQ(relativeToCurrentDirectory((here.parent_path() / "elsewhere.vtk").string()),
            (here.parent_path() / "elsewhere.vtk").string());
  EXPECT_EQ(relativeToCurrentDirectory("relative/x.vtk"), "relative/x.vtk");
}

TEST_F(DatasetName, UnknownNameListsTheDatasets) {
  SceneArgs a;
  a.mesh = "blunty";
  try {
    resolveDatasetName(a, manifest());
    FAIL() << "unknown names are an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file, and no dataset of that name"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("datasets: toy, far"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace umvr
