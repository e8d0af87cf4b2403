// Tests of the image comparison (image_diff.h), of `umvr diff` run as a process on images made
// here, and of the accuracy/plot scripts failing loudly when their input is missing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "image_diff.h"
#include "scene.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

Image filled(int w, int h, float v) {
  Image img(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) img.set(i, j, {v, v, v, v});
  return img;
}

TEST(ImageDiff, MaskCountsTheDifferingPixelsItCovers) {
  Image a = filled(4, 2, 0.5f), b = filled(4, 2, 0.5f);
  b.pixel(1, 0)[0] = 0.75f;
  b.pixel(3, 1)[1] = std::numeric_limits<float>::quiet_NaN();  // a NaN pixel differs
  std::vector<std::uint8_t> mask(8, 0);
  mask[1] = 1;          // over pixel (1, 0)
  mask[2] = 1;          // over an equal pixel
  const ImageDiff d = compareImages(a, b, {1e-6}, "a", "b", &mask);
  EXPECT_EQ(d.over[0].pixels, 2u);
  EXPECT_EQ(d.over[0].pixelsInMask, 1u);
  mask[7] = 1;          // and now over the NaN pixel (3, 1)
  EXPECT_EQ(compareImages(a, b, {1e-6}, "a", "b", &mask).over[0].pixelsInMask, 2u);
  const std::vector<std::uint8_t> small(4, 1);
  EXPECT_THROW(compareImages(a, b, {1e-6}, "a", "b", &small), InputError);
}

TEST(ImageDiff, KnownErrorsGiveKnownStatistics) {
  Image a = filled(8, 4, 0.5f), b = filled(8, 4, 0.5f);
  // One pixel off by 0.25 in red only, one off by 1e-5 in all channels.
  b.pixel(3, 1)[0] += 0.25f;
  for (int c = 0; c < 4; ++c) b.pixel(6, 2)[c] += 1e-5f;
  const ImageDiff d = compareImages(a, b, {1e-3, 1e-6, 0.3});
  const double e1 = double(b.pixel(3, 1)[0]) - 0.5, e2 = double(b.pixel(6, 2)[0]) - 0.5;
  EXPECT_DOUBLE_EQ(d.maxAbs, e1);
  EXPECT_EQ(d.maxI, 3);
  EXPECT_EQ(d.maxJ, 1);
  const double channels = 8 * 4 * 4;
  EXPECT_NEAR(d.meanAbs, (e1 + 4 * e2) / channels, 1e-15);
  EXPECT_NEAR(d.rms, std::sqrt((e1 * e1 + 4 * e2 * e2) / channels), 1e-15);
  EXPECT_NEAR(d.psnrDb, -20 * std::log10(d.rms), 1e-9);
  ASSERT_EQ(d.over.size(), 3u);
  EXPECT_EQ(d.over[0].pixels, 1u);  // > 1e-3: only the 0.25 pixel
  EXPECT_EQ(d.over[1].pixels, 2u);  // > 1e-6: both
  EXPECT_EQ(d.over[2].pixels, 0u);  // > 0.3: none
}

TEST(ImageDiff, IdenticalImagesHaveInfinitePsnr) {
  const Image a = filled(5, 5, 0.2f);
  const ImageDiff d = compareImages(a, a, {0});
  EXPECT_EQ(d.maxAbs, 0);
  EXPECT_EQ(d.rms, 0);
  EXPECT_TRUE(std::isinf(d.psnrDb));
  EXPECT_EQ(d.over[0].pixels, 0u);
  EXPECT_EQ(d.maxI, -1);
}

TEST(ImageDiff, NanPixelsAreCountedAndOverEveryThreshold) {
  Image a = filled(4, 4, 0.1f), b = filled(4, 4, 0.1f);
  b.pixel(2, 2)[1] = std::numeric_limits<float>::quiet_NaN();
  const ImageDiff d = compareImages(a, b, {1e9});
  EXPECT_EQ(d.nanPixelsA, 0u);
  EXPECT_EQ(d.nanPixelsB, 1u);
  EXPECT_TRUE(std::isinf(d.maxAbs));
  EXPECT_EQ(d.over[0].pixels, 1u);
  EXPECT_EQ(d.rms, 0);  // the finite pixels agree
}

TEST(ImageDiff, SizeMismatchIsAnInputError) {
  EXPECT_THROW(compareImages(filled(4, 4, 0), filled(4, 5, 0), {}), InputError);
}

TEST(ImageDiff, HeatmapIsBlackWhereEqualAndBrighterForLargerErrors) {
  Image a = filled(3, 1, 0.5f), b = filled(3, 1, 0.5f);
  b.pixel(1, 0)[0] += 1e-6f;
  b.pixel(2, 0)[0] += 1e-2f;
  const Image h = differenceHeatmap(a, b, 1e-8);
  auto luminance = [&](int i) { return h.pixel(i, 0)[0] + h.pixel(i, 0)[1] + h.pixel(i, 0)[2]; };
  EXPECT_EQ(luminance(0), 0.0f);
  EXPECT_GT(luminance(1), 0.0f);
  EXPECT_GT(luminance(2), luminance(1));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(h.pixel(i, 0)[3], 1.0f);
}

// --- the command and the scripts, run as processes ---

// This test runs as <build>/harness/harness_test; the build folder sits in the source tree.
fs::path buildDir() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path();
}

fs::path sourceDir() {
  const char* s = std::getenv("UMVR_SOURCE_DIR");
  return s ? fs::path(s) : buildDir().parent_path();
}

fs::path umvrBinary() { return buildDir() / "bin" / "umvr"; }

struct Result {
  int status = -1;
  std::string output;
};

Result runShell(const std::string& command) {
  Result r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

class DiffCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
    dir_ = fs::temp_directory_path() / ("umvr-diff-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(DiffCommand, ReportsTheDifferenceOfTwoImagesAndWritesAHeatmap) {
  Image a = filled(16, 8, 0.25f), b = filled(16, 8, 0.25f);
  b.pixel(5, 3)[2] += 0.125f;  // exactly representable: max abs is exactly 0.125
  a.write(path("a.exr"));
  b.write(path("b.tif"));
  const Result r = runShell(umvrBinary().string() + " diff " + path("a.exr") + " " + path("b.tif") +
                            " --json --threshold 0.1 --fail 0.2 --warn 0.2 --heatmap " + path("h.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"maxAbs\": 0.125"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"pixels\": 1,"), std::string::npos) << r.output;
  const Image h = Image::read(path("h.png"));
  EXPECT_EQ(h.width(), 16);
  EXPECT_GT(h.pixel(5, 3)[0], 0.0f);
  EXPECT_EQ(h.pixel(0, 0)[0], 0.0f);
}

// umvr folds on a mesh with one folded face (tets 0 and 1 both above the face 0 1 2) and a
// separate good tet: of two differing pixels, the one over the folded pair is counted there.
TEST_F(DiffCommand, FoldsCountsTheDifferingPixelsOverFoldedCells) {
  {
    std::ofstream off(path("folded.off"));
    off << "9 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0.2 0.2 0.5 0\n"
           "3 0 0 0\n4 0 0 0\n3 1 0 0\n3 0 1 0\n0 1 2 3\n0 1 2 4\n5 6 7 8\n";
  }
  SceneArgs scene;
  scene.mesh = path("folded.off");
  scene.size = "64x64";
  scene.dir = "0,0,-1";
  const Mesh mesh = loadSceneMesh(scene);
  const Camera camera(buildView(scene, mesh));
  const Vec3 over = camera.project({0.2, 0.2, 0}), beside = camera.project({3.2, 0.2, 0});
  Image a = filled(64, 64, 0.25f), b = filled(64, 64, 0.25f);
  b.pixel(int(over.x), int(over.y))[0] += 0.5f;
  b.pixel(int(beside.x), int(beside.y))[0] += 0.5f;
  a.write(path("a.exr"));
  b.write(path("b.exr"));
  const std::string folds = umvrBinary().string() + " folds --mesh " + path("folded.off") + " --size 64x64 --dir 0,0,-1";
  const Result r = runShell(folds + " --diff " + path("a.exr") + " " + path("b.exr") + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["foldedFaces"], 1);
  EXPECT_EQ(j["foldedFaceCells"], 2);
  EXPECT_GT(j["footprintPixels"].get<int>(), 0);
  EXPECT_EQ(j["diff"]["over"][0]["pixels"], 2);
  EXPECT_EQ(j["diff"]["over"][0]["underFolds"], 1);
  // Images of another size than the view are an error naming --diff.
  filled(32, 32, 0).write(path("small.exr"));
  const Result bad = runShell(folds + " --diff " + path("small.exr") + " " + path("small.exr"));
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--diff"), std::string::npos) << bad.output;
}

// idiff's exit status: 0 within --warn, 1 within --fail, 2 beyond it; both default to 0.
TEST_F(DiffCommand, ExitStatusFollowsIdiff) {
  Image a = filled(8, 8, 0.25f), b = filled(8, 8, 0.25f);
  b.pixel(2, 3)[1] += 0.125f;
  a.write(path("a.exr"));
  b.write(path("b.exr"));
  const std::string diff = umvrBinary().string() + " diff " + path("a.exr") + " " + path("b.exr");
  EXPECT_EQ(runShell(umvrBinary().string() + " diff " + path("a.exr") + " " + path("a.exr")).status, 0);
  EXPECT_EQ(runShell(diff).status, 2);
  EXPECT_EQ(runShell(diff + " --warn 0.1 --fail 0.2").status, 1);
  EXPECT_EQ(runShell(diff + " --warn 0.2 --fail 0.2").status, 0);
  EXPECT_EQ(runShell(diff + " --warn 0.01 --fail 0.1 --json").status, 2);
  const Result warnOnly = runShell(diff + " --warn 0.3");
  EXPECT_EQ(warnOnly.status, 2);
  EXPECT_NE(warnOnly.output.find("--warn"), std::string::npos) << warnOnly.output;
}

// A header's claimed size is checked against the file before the pixels are allocated.
TEST_F(DiffCommand, PfmClaimingMorePixelsThanItHoldsIsRefusedNamingIt) {
  std::ofstream(path("big.pfm"), std::ios::binary) << "PF\n8000 8000\n-1.0\n" << std::string(1200, '\0');
  filled(4, 4, 0).write(path("a.exr"));
  const Result r = runShell(umvrBinary().string() + " diff " + path("a.exr") + " " + path("big.pfm"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("big.pfm: truncated: a 8000x8000 PFM needs 768000000 bytes"), std::string::npos) << r.output;
}

TEST_F(DiffCommand, MissingFileExitsTwoNamingIt) {
  filled(4, 4, 0).write(path("a.exr"));
  const Result r = runShell(umvrBinary().string() + " diff " + path("a.exr") + " " + path("missing.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing.exr: no such file"), std::string::npos) << r.output;
}

TEST_F(DiffCommand, SizeMismatchExitsTwoWithBothSizes) {
  filled(4, 4, 0).write(path("a.exr"));
  filled(4, 6, 0).write(path("b.exr"));
  const Result r = runShell(umvrBinary().string() + " diff " + path("a.exr") + " " + path("b.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("4x4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4x6"), std::string::npos) << r.output;
}

// Every accuracy and plot script must stop with a non-zero exit and a message naming what is
// missing, rather than write an empty table or plot.
class ScriptsOnMissingInput : public ::testing::TestWithParam<std::string> {};

TEST_P(ScriptsOnMissingInput, FailLoudly) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path script = sourceDir() / GetParam();
  ASSERT_TRUE(fs::exists(script)) << script;
  const fs::path empty = fs::temp_directory_path() / ("umvr-empty-results-" + std::to_string(::getpid()));
  fs::create_directories(empty);
  const Result r =
      runShell("/usr/bin/python3 " + script.string() + " --results " + empty.string() + " --out " + (empty / "out").string());
  std::error_code ec;
  const bool wroteSomething = fs::exists(empty / "out") && !fs::is_empty(empty / "out", ec);
  fs::remove_all(empty, ec);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("missing"), std::string::npos) << r.output;
  EXPECT_FALSE(wroteSomething);
}

INSTANTIATE_TEST_SUITE_P(Plots, ScriptsOnMissingInput,
                         ::testing::Values("plots/plot_resolution.py", "plots/plot_paper_ratios.py",
                                           "plots/plot_cache.py", "plots/plot_speed_vs_error.py",
                                           "plots/plot_gallery.py"),
                         [](const auto& info) {
                           std::string n = fs::path(info.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum((unsigned char)c)) c = '_';
                           return n;
                         });

TEST(ScriptsOnMissingInput, RobustnessWithoutHardCasesFailsNamingThem) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = fs::temp_directory_path() / ("umvr-no-hardcases-" + std::to_string(::getpid()));
  fs::create_directories(dir / "hardcases");
  const Result r = runShell("/usr/bin/python3 " + (sourceDir() / "harness/accuracy/robustness.py").string() +
                            " --hardcases " + (dir / "hardcases").string() + " --results " + (dir / "results").string());
  std::error_code ec;
  const bool wrote = fs::exists(dir / "results" / "robustness.md");
  fs::remove_all(dir, ec);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("scene.json missing"), std::string::npos) << r.output;
  EXPECT_FALSE(wrote);
}

TEST(ScriptsOnMalformedInput, RobustnessRejectsABadSceneJson) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = fs::temp_directory_path() / ("umvr-bad-hardcase-" + std::to_string(::getpid()));
  fs::create_directories(dir / "hardcases" / "broken");
  std::ofstream(dir / "hardcases" / "broken" / "scene.json") << "{\"name\": \"broken\", ";
  const Result r = runShell("/usr/bin/python3 " + (sourceDir() / "harness/accuracy/robustness.py").string() +
                            " --hardcases " + (dir / "hardcases").string() + " --results " + (dir / "results").string());
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("malformed"), std::string::npos) << r.output;
}

TEST(ScriptsOnMalformedInput, SpeedVsErrorPlotRejectsABadCsv) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = fs::temp_directory_path() / ("umvr-bad-results-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "speed-vs-error.csv") << "algorithm,whatever\nvfray,1\n";
  const Result r = runShell("/usr/bin/python3 " + (sourceDir() / "plots/plot_speed_vs_error.py").string() +
                            " --results " + dir.string() + " --out " + (dir / "out").string());
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("malformed"), std::string::npos) << r.output;
}

// readme_tables.py rewrites the measured section of an algorithm README from a matrix's raw
// results (here a one-cell matrix run for the test) and leaves the rest of the README alone;
// without results it fails and writes nothing.
TEST(ScriptsOnResults, ReadmeTablesRewriteOnlyTheMeasuredSection) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-readme-tables-" + std::to_string(::getpid()));
  fs::create_directories(dir / "algos" / "vfray");
  std::ofstream(dir / "smoke.json") << R"({"name": "smoke", "algorithms": ["vfray"], "datasets": [{"name": "cube",
      "mesh": "builtin:cube-4-tet5"}], "sizes": [16], "repeat": 1, "timeLimitSeconds": 120})";
  const std::string prose = "# vfray\n\nProse that must stay.\n\n";
  std::ofstream(dir / "algos" / "vfray" / "README.md") << prose << "## Measured in the matrix\n\nold numbers\n";
  const std::string tables = "/usr/bin/python3 " + (sourceDir() / "harness/tables/readme_tables.py").string() +
                             " --algorithms-dir " + (dir / "algos").string() + " --raw ";
  const Result none = runShell(tables + (dir / "raw" / "smoke").string());
  EXPECT_NE(none.status, 0) << none.output;
  const Result m = runShell(umvrBinary().string() + " matrix " + (dir / "smoke.json").string() + " --raw-dir " +
                            (dir / "raw").string() + " --manifest " + (dir / "none.json").string());
  ASSERT_EQ(m.status, 0) << m.output;
  const Result r = runShell(tables + (dir / "raw" / "smoke").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream cellFile(dir / "raw" / "smoke" / "vfray" / "cube" / "16.json");
  const nlohmann::json cell = nlohmann::json::parse(cellFile);
  char heap[32];
  std::snprintf(heap, sizeof heap, "| %.1f |", cell["heap"]["peakBytes"].get<double>() / 1e6);
  std::ifstream f(dir / "algos" / "vfray" / "README.md");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string readme = ss.str();
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_EQ(readme.rfind(prose, 0), 0u) << readme;
  EXPECT_EQ(readme.find("old numbers"), std::string::npos) << readme;
  EXPECT_NE(readme.find("| cube | 16² |"), std::string::npos) << readme;
  EXPECT_NE(readme.find(heap), std::string::npos) << heap << "\n" << readme;
}

// A matrix of VF-Ray and ME-Ray on a small cube named `dataset` at `sizes` (a JSON list), with
// statistics frames at 16², run into dir/raw/smoke.
Result runSmokeMatrix(const fs::path& dir, const std::string& dataset, const std::string& sizes = "[16]") {
  fs::create_directories(dir);
  std::ofstream(dir / "smoke.json") << R"({"name": "smoke", "algorithms": ["vfray", "meray"], "datasets": [{"name": ")"
                                    << dataset << R"(", "mesh": "builtin:cube-4-tet5"}], "sizes": )" << sizes
                                    << R"(, "repeat": 1, "statisticsSizes": [16], "timeLimitSeconds": 120})";
  return runShell(umvrBinary().string() + " matrix " + (dir / "smoke.json").string() + " --raw-dir " +
                  (dir / "raw").string() + " --manifest " + (dir / "none.json").string());
}

// The line of a markdown table that starts with `prefix` (empty when there is none).
std::string tableLine(const std::string& table, const std::string& prefix) {
  const std::size_t row = table.find(prefix);
  return row == std::string::npos ? std::string() : table.substr(row, table.find('\n', row) - row);
}

// Every CPU probe of a raw result set to `seconds`: a test's own busy machine must not decide
// which runs the tables mark host-slow (§).
void setProbes(nlohmann::json& result, double seconds) {
  for (const char* probe : {"probeSeconds", "probeSecondsAfter", "memoryProbeSeconds", "memoryProbeSecondsAfter",
                            "throughputProbeSeconds", "throughputProbeSecondsAfter"})
    for (auto& t : result["cpuChoice"][probe]) t = seconds;
}

// make_tables.py from dir/raw/smoke into dir/out.
Result makeSmokeTables(const fs::path& dir) {
  return runShell("/usr/bin/python3 " + (sourceDir() / "harness/tables/make_tables.py").string() + " --raw " +
                  (dir / "raw" / "smoke").string() + " --out " + (dir / "out").string());
}

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// make_tables.py from dir/raw/smoke, and the section of dir/out/CLAIMS.md whose heading holds
// `heading` (empty when there is none).
std::string smokeClaim(const fs::path& dir, const std::string& heading) {
  const Result r = makeSmokeTables(dir);
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string claims = readText(dir / "out" / "CLAIMS.md");
  const std::size_t at = claims.find(heading);
  return at == std::string::npos ? std::string() : claims.substr(at, claims.find("\n## ", at) - at);
}

// The peer table has one repeat count: a run with another one that would drop rows it does not
// measure again fails before measuring, names the count to pass, and leaves the table as it was.
TEST(ScriptsOnMalformedInput, PeerTableRefusesARepeatCountThatWouldDropRows) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = fs::temp_directory_path() / ("umvr-peer-repeat-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string table = R"({"repeat": 1, "rows": [{"dataset": "blunt", "size": 1024, "algorithm": "vfray"}]})";
  std::ofstream(dir / "peers.json") << table;
  const Result r = runShell("/usr/bin/python3 " + (sourceDir() / "harness/tables/peer_table.py").string() +
                            " --results " + dir.string() + " --work " + (dir / "work").string() +
                            " --datasets blunt --sizes 512 --repeat 3");
  const std::string after = readText(dir / "peers.json");
  const bool wroteTable = fs::exists(dir / "peers.md");
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("measured with --repeat 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Pass --repeat 1"), std::string::npos) << r.output;
  EXPECT_EQ(after, table);
  EXPECT_FALSE(wroteTable);
}

// The tables show the paper's printed value beside ours in every cell, list the paper's rows
// that were not run, and the cache table gives the paper's own sentence.
TEST(ScriptsOnResults, TablesShowThePaperBesideOurs) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-paper-tables-" + std::to_string(::getpid()));
  const Result m = runSmokeMatrix(dir, "blunt");
  ASSERT_EQ(m.status, 0) << m.output;
  const Result r = makeSmokeTables(dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table2 = readText(dir / "out" / "table2.md"), table3 = readText(dir / "out" / "table3.md"),
                    cache = readText(dir / "out" / "cache.md");
  std::error_code ec;
  fs::remove_all(dir, ec);
  // results/paper/table2_memory.csv: blunt 512x512 VF-Ray 14 MB, ME-Ray 404 %.
  EXPECT_NE(table2.find("| blunt | 512x512 | not run (paper: 14) | not run (paper: 404%) |"), std::string::npos)
      << table2;
  EXPECT_NE(table2.find("| delta | 8192x8192 |"), std::string::npos) << table2;
  EXPECT_NE(table3.find("| blunt | 512x512 | not run (paper: 1.9) | not run (paper: 139%) |"), std::string::npos)
      << table3;
  EXPECT_NE(table2.find("| blunt | 16x16 | "), std::string::npos) << table2;
  EXPECT_NE(cache.find("near 0%"), std::string::npos) << cache;
}

// A matrix's option sets give an algorithm's variant a column of its own in the tables beside
// the paper's configuration, its ratio to VF-Ray from its own result (the memory table, since
// heap bytes do not vary between runs), and rows of its own in its README's measured section.
TEST(ScriptsOnResults, TablesGiveAVariantItsOwnColumn) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-variant-tables-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "smoke.json")
      << R"({"name": "smoke", "algorithms": ["vfray", "zsweep"], "datasets": [{"name": "cube", "mesh": )"
      << R"("builtin:cube-4-tet5"}], "sizes": [16], "repeat": 1, "timeLimitSeconds": 120, )"
      << R"("options": {"zsweep": [[], ["bandPixels=64"]]}})";
  const Result m = runShell(umvrBinary().string() + " matrix " + (dir / "smoke.json").string() + " --raw-dir " +
                            (dir / "raw").string() + " --manifest " + (dir / "none.json").string());
  ASSERT_EQ(m.status, 0) << m.output;
  const Result r = makeSmokeTables(dir);
  ASSERT_EQ(r.status, 0) << r.output;
  auto heap = [&](const std::string& file) {
    std::ifstream in(dir / "raw" / "smoke" / file);
    return nlohmann::json::parse(in)["heap"]["peakBytes"].get<double>();
  };
  const double vfray = heap("vfray/cube/16.json"), whole = heap("zsweep/cube/16.json"),
               banded = heap("zsweep/cube/16-bandPixels-64.json");
  // The README sections too: the variant's rows beside the default's, and no options column
  // for an algorithm without variants.
  for (const char* algo : {"vfray", "zsweep"}) {
    fs::create_directories(dir / "algos" / algo);
    std::ofstream(dir / "algos" / algo / "README.md") << "# " << algo << "\n";
  }
  const Result readmes = runShell("/usr/bin/python3 " + (sourceDir() / "harness/tables/readme_tables.py").string() +
                                  " --algorithms-dir " + (dir / "algos").string() + " --raw " +
                                  (dir / "raw" / "smoke").string());
  ASSERT_EQ(readmes.status, 0) << readmes.output;
  const std::string zsweepReadme = readText(dir / "algos" / "zsweep" / "README.md"),
                    vfrayReadme = readText(dir / "algos" / "vfray" / "README.md");
  const std::string table2 = readText(dir / "out" / "table2.md"), table3 = readText(dir / "out" / "table3.md");
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(zsweepReadme.find("| cube | 16² | default | "), std::string::npos) << zsweepReadme;
  EXPECT_NE(zsweepReadme.find("| cube | 16² | bandPixels=64 | "), std::string::npos) << zsweepReadme;
  EXPECT_NE(vfrayReadme.find("| dataset | image | render wall s |"), std::string::npos) << vfrayReadme;
  const std::string header = "| Dataset | Image | VF-Ray (MB) | ZSweep (% of VF-Ray) | ZSweep (bandPixels=64) (% of VF-Ray) |";
  EXPECT_NE(table2.find(header), std::string::npos) << table2;
  EXPECT_NE(table3.find("| ZSweep (% of VF-Ray) | ZSweep (bandPixels=64) (% of VF-Ray) |"), std::string::npos) << table3;
  char expected[128];
  std::snprintf(expected, sizeof expected, "| %.0f%% | %.0f%% |", 100 * whole / vfray, 100 * banded / vfray);
  EXPECT_NE(tableLine(table2, "| cube | 16x16 | ").find(expected), std::string::npos) << expected << "\n" << table2;
}

// A run whose frames waited while another process held their CPU is marked in the time tables,
// with a note that says how to measure it again; the memory table is not marked (sharing a
// CPU does not change it).
TEST(ScriptsOnResults, TimeTablesMarkRunsThatSharedTheirCpu) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-contended-tables-" + std::to_string(::getpid()));
  const Result m = runSmokeMatrix(dir, "cube");
  ASSERT_EQ(m.status, 0) << m.output;
  // The test's own machine may be busy: set both runs' wall times from their CPU times.
  for (const auto& [algorithm, wallPerCpu] : {std::pair{"vfray", 1.0}, std::pair{"meray", 3.0}}) {
    const fs::path p = dir / "raw" / "smoke" / algorithm / "cube" / "16.json";
    std::ifstream in(p);
    nlohmann::json j = nlohmann::json::parse(in);
    in.close();
    nlohmann::json& wall = j["renderSeconds"]["all"];
    for (std::size_t i = 0; i < wall.size(); ++i)
      wall[i] = wallPerCpu * j["renderCpuSeconds"]["all"][i].get<double>() + (wallPerCpu > 1 ? 0.01 : 0.0);
    setProbes(j, 0.010);
    std::ofstream(p) << j.dump(2);
  }
  const Result r = makeSmokeTables(dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table2 = readText(dir / "out" / "table2.md"), table3 = readText(dir / "out" / "table3.md");
  std::error_code ec;
  fs::remove_all(dir, ec);
  const std::string line = tableLine(table3, "| cube | 16x16 | ");
  ASSERT_FALSE(line.empty()) << table3;
  EXPECT_EQ(line.find("‡"), line.rfind("‡")) << "only ME-Ray's cell: " << line;
  EXPECT_NE(line.find("%‡ |"), std::string::npos) << line;
  EXPECT_NE(table3.find("in 1 of the runs the median frame took more than 2% longer on the wall clock"),
            std::string::npos)
      << table3;
  EXPECT_NE(table3.find("RERUN_CONTENDED=1"), std::string::npos) << table3;
  EXPECT_NE(table3.find("Measuring these 2 runs took 0 h 00 min"), std::string::npos) << table3;
  EXPECT_EQ(table2.find("‡"), std::string::npos) << table2;
}

// A run whose cache or memory probe (before or after it) was much slower than the median of
// that probe over the runs is marked in the time tables, named in the note with the probe that
// saw it, and the pixel-scaling claim says which of its steps rest on such a run.
TEST(ScriptsOnResults, TimeTablesMarkRunsMeasuredWhileTheHostWasSlow) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-host-slow-tables-" + std::to_string(::getpid()));
  const Result m = runSmokeMatrix(dir, "cube", "[16, 32]");
  ASSERT_EQ(m.status, 0) << m.output;
  // The test's own machine may drift: set every probe, then slow two of them down.
  for (const char* algorithm : {"vfray", "meray"})
    for (const char* size : {"16", "32"}) {
      const fs::path p = dir / "raw" / "smoke" / algorithm / "cube" / (std::string(size) + ".json");
      nlohmann::json j = nlohmann::json::parse(readText(p));
      // Nor may a busy test machine mark a run ‡ (wall over CPU): wall times set to the CPU's.
      j["renderSeconds"]["all"] = j["renderCpuSeconds"]["all"];
      j["renderSeconds"]["median"] = j["renderCpuSeconds"]["median"];
      nlohmann::json& c = j["cpuChoice"];
      ASSERT_TRUE(c.contains("probeSecondsAfter")) << c.dump();
      setProbes(j, 0.010);
      if (std::string(algorithm) == "meray" && std::string(size) == "16") c["probeSecondsAfter"][0] = 0.020;
      if (std::string(algorithm) == "vfray" && std::string(size) == "32")
        for (auto& t : c["probeSeconds"]) t = 0.030;
      // Slow at memory alone, by less than the others but more than its threshold (25 %); a
      // memory probe within it marks nothing.
      if (std::string(algorithm) == "meray" && std::string(size) == "32") c["memoryProbeSecondsAfter"][0] = 0.013;
      if (std::string(algorithm) == "vfray" && std::string(size) == "16") c["memoryProbeSecondsAfter"][0] = 0.012;
      // The throughput probe is read too: within its threshold it marks nothing, and far beyond
      // it it is the slowdown a marked run is listed by.
      if (std::string(algorithm) == "vfray" && std::string(size) == "16")
        for (auto& t : c["throughputProbeSeconds"]) t = 0.012;  // 20 %: within its threshold (25 %)
      if (std::string(algorithm) == "vfray" && std::string(size) == "32") c["throughputProbeSecondsAfter"][0] = 0.040;
      std::ofstream(p) << j.dump(2);
    }
  const Result r = makeSmokeTables(dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table3 = readText(dir / "out" / "table3.md"), claims = readText(dir / "out" / "CLAIMS.md");
  std::error_code ec;
  fs::remove_all(dir, ec);
  const std::string line = tableLine(table3, "| cube | 16x16 | ");
  ASSERT_FALSE(line.empty()) << table3;
  EXPECT_EQ(line.find("§"), line.rfind("§")) << "only ME-Ray's cell: " << line;
  EXPECT_NE(line.find("%§ |"), std::string::npos) << line;
  const std::string line32 = tableLine(table3, "| cube | 32x32 | ");
  EXPECT_NE(line32.find("§"), line32.rfind("§")) << "VF-Ray's and ME-Ray's cells: " << line32;
  EXPECT_NE(table3.find("in 3 of the 4 probed runs a probe"), std::string::npos) << table3;
  EXPECT_NE(table3.find("slowest: VF-Ray cube 32x32 4.00× (throughput), ME-Ray cube 16x16 2.00× (cache), ME-Ray "
                        "cube 32x32 1.30× (memory)"),
            std::string::npos)
      << table3;
  EXPECT_NE(table3.find("the memory probe (since stop 20) on 4, the throughput probe (since stop 21) on 4."),
            std::string::npos)
      << table3;
  EXPECT_NE(claims.find("cube 16x16 → 32x32: "), std::string::npos) << claims;
  EXPECT_NE(claims.find("§ host slow at 32x32"), std::string::npos) << claims;
  EXPECT_NE(claims.find("Steps with a run measured while the host was slow (§, results/table3.md): 1 of 1; no "
                        "step is without one."), std::string::npos) << claims;
}

// The face-creation claim is checked on VF-Ray's histogram: it holds where more than half the
// distinct faces were created once or twice, and the verdict says where it does not.
TEST(ScriptsOnResults, FaceCreationClaimFollowsTheHistogram) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-face-claim-" + std::to_string(::getpid()));
  const Result m = runSmokeMatrix(dir, "cube");
  ASSERT_EQ(m.status, 0) << m.output;
  auto claim = [&]() { return smokeClaim(dir, "Face creation"); };
  const std::string measured = claim();
  EXPECT_NE(measured.find("Verdict: **holds**"), std::string::npos) << "a cube's faces are created once:\n" << measured;
  // Most faces created three times: the claim fails on this dataset, and the verdict says why.
  const fs::path p = dir / "raw" / "smoke" / "vfray" / "cube" / "16.json";
  nlohmann::json j = nlohmann::json::parse(readText(p));
  j["frame"]["faceCreationHistogram"] = {0, 10, 0, 30};
  std::ofstream(p) << j.dump(2);
  const std::string edited = claim();
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(edited.find("25.0% of 40 distinct faces created once or twice"), std::string::npos) << edited;
  EXPECT_NE(edited.find("Verdict: **does not hold**."), std::string::npos) << edited;
  EXPECT_NE(edited.find("created again for each of its neighbours"), std::string::npos) << edited;
}

// The time claim compares VF-Ray's CPU time at sizes four times the pixels apart: a factor
// of 4 holds, one of 8 does not.
TEST(ScriptsOnResults, TimeClaimComparesSizesFourTimesThePixelsApart) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-time-claim-" + std::to_string(::getpid()));
  const Result m = runSmokeMatrix(dir, "cube");
  ASSERT_EQ(m.status, 0) << m.output;
  const fs::path small = dir / "raw" / "smoke" / "vfray" / "cube" / "16.json";
  // A cell the matrix was stopped in is no result, and no reason to fail the tables.
  std::ofstream(dir / "raw" / "smoke" / "meray" / "cube" / "64.json")
      << R"({"status": "interrupted", "reason": "signal 15", "cell": {"algorithm": "meray"}})";
  auto claimWithFactor = [&](double factor) {
    nlohmann::json j = nlohmann::json::parse(readText(small));
    j["renderCpuSeconds"]["median"] = 0.5;
    std::ofstream(small) << j.dump(2);
    j["cell"]["size"] = "32x32";
    j["renderCpuSeconds"]["median"] = 0.5 * factor;
    std::ofstream(small.parent_path() / "32.json") << j.dump(2);
    return smokeClaim(dir, "Time grows in proportion");
  };
  const std::string four = claimWithFactor(4), eight = claimWithFactor(8);
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(four.find("- cube 16x16 → 32x32: 0.500 → 2.000 s, ×4.00"), std::string::npos) << four;
  EXPECT_NE(four.find("Verdict: **holds**."), std::string::npos) << four;
  EXPECT_NE(eight.find("×8.00"), std::string::npos) << eight;
  EXPECT_NE(eight.find("Verdict: **does not hold**."), std::string::npos) << eight;
}

// make peer-table runs for hours: a rerun takes the rows of the run before instead of measuring
// them again, and a renderer that did not end in the time allowed at one size is not tried at
// the larger sizes of that dataset.
TEST(ScriptsOnResults, PeerTableRerunKeepsItsRowsAndSkipsWhatTimedOut) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  if (!fs::exists(umvrBinary())) GTEST_SKIP() << "umvr not built at " << umvrBinary();
  const fs::path dir = fs::temp_directory_path() / ("umvr-peer-table-" + std::to_string(::getpid()));
  auto peerTable = [&](const std::string& sub, const std::string& extra) {
    return runShell("/usr/bin/python3 " + (sourceDir() / "harness/tables/peer_table.py").string() + " --umvr " +
                    umvrBinary().string() + " --datasets default --algorithms vfray --peers --repeat 1 --results " +
                    (dir / sub).string() + " --work " + (dir / sub / "work").string() + " " + extra);
  };
  auto rows = [&](const std::string& sub) {
    return nlohmann::json::parse(readText(dir / sub / "peers.json"))["rows"];
  };
  // The test's own machine may be busy: a row's wall time is set from its CPU time.
  auto setWall = [&](const std::string& sub, double wallPerCpu) {
    nlohmann::json report = nlohmann::json::parse(readText(dir / sub / "peers.json"));
    nlohmann::json& row = report["rows"][0];
    row["renderSeconds"] = wallPerCpu * row["renderCpuSeconds"].get<double>() + (wallPerCpu > 1 ? 0.01 : 0.0);
    std::ofstream(dir / sub / "peers.json") << report.dump(2);
  };
  const Result first = peerTable("a", "--sizes 16");
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_EQ(rows("a").size(), 1u) << rows("a").dump();
  EXPECT_EQ(rows("a")[0]["status"], "ok");
  setWall("a", 1);
  const nlohmann::json before = rows("a");
  const Result again = peerTable("a", "--sizes 16");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("default-16: done in an earlier run"), std::string::npos) << again.output;
  EXPECT_EQ(rows("a")[0]["renderSeconds"], before[0]["renderSeconds"]) << "the row was not measured again";
  const Result forced = peerTable("a", "--sizes 16 --force");
  ASSERT_EQ(forced.status, 0) << forced.output;
  EXPECT_EQ(forced.output.find("done in an earlier run"), std::string::npos) << forced.output;
  // A row of ours that another revision of the algorithm measured is measured again.
  ASSERT_TRUE(rows("a")[0].contains("algorithmRevision")) << rows("a").dump();
  {
    nlohmann::json report = nlohmann::json::parse(readText(dir / "a" / "peers.json"));
    report["rows"][0]["algorithmRevision"] = report["rows"][0]["algorithmRevision"].get<int>() + 1;
    std::ofstream(dir / "a" / "peers.json") << report.dump(2);
  }
  setWall("a", 1);
  const Result revised = peerTable("a", "--sizes 16");
  ASSERT_EQ(revised.status, 0) << revised.output;
  EXPECT_EQ(revised.output.find("done in an earlier run"), std::string::npos) << revised.output;
  // A row whose frame waited for its CPU is measured again.
  setWall("a", 3);
  const Result shared = peerTable("a", "--sizes 16");
  ASSERT_EQ(shared.status, 0) << shared.output;
  EXPECT_EQ(shared.output.find("done in an earlier run"), std::string::npos) << shared.output;

  // The table alone is written again from peers.json, with the mark of the row that shared its CPU.
  setWall("a", 3);
  fs::remove(dir / "a" / "peers.md");
  const Result tableOnly = peerTable("a", "--table-only");
  ASSERT_EQ(tableOnly.status, 0) << tableOnly.output;
  EXPECT_NE(readText(dir / "a" / "peers.md").find("‡: another process shared the run's CPU"), std::string::npos)
      << readText(dir / "a" / "peers.md");

  // No frame ends in a millisecond: 16² times out, 32² is not tried, and a rerun keeps both.
  const Result slow = peerTable("b", "--sizes 32 16 --timeout 0.001");
  ASSERT_EQ(slow.status, 0) << slow.output;
  const nlohmann::json timedOut = rows("b");
  ASSERT_EQ(timedOut.size(), 2u) << timedOut.dump();
  EXPECT_EQ(timedOut[0]["size"], 16);
  EXPECT_EQ(timedOut[0]["status"].get<std::string>().rfind("hang", 0), 0u) << timedOut[0].dump();
  EXPECT_EQ(timedOut[1]["size"], 32);
  EXPECT_EQ(timedOut[1]["status"], "skipped: did not end in 0.001 s at 16²") << timedOut[1].dump();
  const Result slowAgain = peerTable("b", "--sizes 16 32 --timeout 0.001");
  ASSERT_EQ(slowAgain.status, 0) << slowAgain.output;
  EXPECT_NE(slowAgain.output.find("default-32: done in an earlier run"), std::string::npos) << slowAgain.output;
  // A later run with more time still skips the larger size, naming the time the run that
  // timed out had (not its own).
  const Result longer = peerTable("b", "--sizes 64 --timeout 600");
  ASSERT_EQ(longer.status, 0) << longer.output;
  const nlohmann::json three = rows("b");
  ASSERT_EQ(three.size(), 3u) << three.dump();
  EXPECT_EQ(three[2]["size"], 64);
  EXPECT_EQ(three[2]["status"], "skipped: did not end in 0.001 s at 16²") << three[2].dump();

  // A run of fewer cells (or one stopped before it reached them) leaves the others' rows.
  const Result fewer = peerTable("a", "--sizes 8");
  ASSERT_EQ(fewer.status, 0) << fewer.output;
  const nlohmann::json both = rows("a");
  ASSERT_EQ(both.size(), 2u) << both.dump();
  EXPECT_EQ(both[0]["size"], 8);
  EXPECT_EQ(both[1]["size"], 16);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace umvr
