// Trust tests for the measurement harness (DESIGN.md §5): the parent's wait4 peak RSS and the
// heap counter see a known allocation; crashing and timed-out children are recorded as
// failed while the matrix goes on; a tiny matrix writes every field and a rerun skips it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cachegrind.h"
#include "child_process.h"
#include "matrix_config.h"
#include "perf_counters.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class HarnessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("umvr-harness-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static json readJson(const std::string& p) {
    std::ifstream f(p);
    return json::parse(f);
  }
  ChildResult umvr(std::vector<std::string> args, ChildLimits limits = {}) {
    args.insert(args.begin(), UMVR_EXE);
    return runChild(args, limits, path("child.log"));
  }
  std::string writeConfig(const json& config) {
    const std::string p = path(config["name"].get<std::string>() + ".json");
    std::ofstream(p) << config.dump(2);
    return p;
  }
  ChildResult matrix(const std::string& config, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"matrix", config, "--raw-dir", path("raw"), "--manifest", path("none.json")};
    args.insert(args.end(), extra.begin(), extra.end());
    return umvr(args);
  }
  fs::path dir_;
};

TEST_F(HarnessTest, KnownAllocationSeenByWait4RssAndHeapCounter) {
  // Large enough that the ~7 MB by which a small process's ru_maxrss exceeds its steady RSS on
  // this machine (start-up transients of its shared libraries) stays within the tolerance.
  const std::uint64_t bytes = 384ull << 20;
  auto run = [&](std::uint64_t n, const std::string& out) {
    const ChildResult r = umvr({"run", "--mesh", "builtin:cube-2-tet5", "--selftest-allocate", std::to_string(n),
                                "--out", path(out)});
    EXPECT_TRUE(r.ok()) << r.outputTail;
    return r;
  };
  const ChildResult none = run(0, "zero.json");
  const ChildResult some = run(bytes, "some.json");
  ASSERT_GT(none.peakRssBytes, 0u);
  const double rssDelta = double(some.peakRssBytes) - double(none.peakRssBytes);
  EXPECT_NEAR(rssDelta, double(bytes), 0.03 * double(bytes));
  const json j = readJson(path("some.json"));
  EXPECT_EQ(j["heap"]["peakBytes"].get<std::uint64_t>(), bytes);
  EXPECT_EQ(j["heap"]["structures"]["selftest"]["peakBytes"].get<std::uint64_t>(), bytes);
}

TEST_F(HarnessTest, CrashAndTimeoutAreRecordedAsFailedAndTheMatrixGoesOn) {
  const std::string config = writeConfig({{"name", "fail"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-3-tet5"}}}},
                                          {"sizes", {16, 24, 8}},
                                          {"repeat", 1},
                                          {"timeLimitSeconds", 3},
                                          {"selftest", {{"crashAtSize", "16x16"}, {"sleepAtSize", "24x24"}}}});
  const ChildResult r = matrix(config);
  ASSERT_TRUE(r.ok()) << r.outputTail;
  const json crashed = readJson(path("raw/fail/reference/cube/16.json"));
  EXPECT_EQ(crashed["status"], "failed");
  EXPECT_NE(crashed["reason"].get<std::string>().find("signal 11"), std::string::npos) << crashed["reason"];
  const json hung = readJson(path("raw/fail/reference/cube/24.json"));
  EXPECT_EQ(hung["status"], "failed");
  EXPECT_NE(hung["reason"].get<std::string>().find("timed out"), std::string::npos) << hung["reason"];
  EXPECT_TRUE(hung["child"]["timedOut"].get<bool>());
  EXPECT_LT(hung["child"]["wallSeconds"].get<double>(), 30.0);
  EXPECT_EQ(readJson(path("raw/fail/reference/cube/8.json"))["status"], "ok");
}

TEST_F(HarnessTest, NonZeroExitKeepsTheChildsMessage) {
  const std::string config = writeConfig({{"name", "bad"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-3-tet5"}}}},
                                          {"options", {{"reference", {{"noSuchOption=1"}}}}},
                                          {"sizes", {8}},
                                          {"repeat", 1}});
  ASSERT_TRUE(matrix(config).ok());
  const json j = readJson(path("raw/bad/reference/cube/8-noSuchOption-1.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["reason"].get<std::string>().find("exit status 2"), std::string::npos) << j["reason"];
  EXPECT_NE(j["reason"].get<std::string>().find("noSuchOption"), std::string::npos) << j["reason"];
}

TEST_F(HarnessTest, MissingDatasetAndUnknownAlgorithmAreSkippedNotFatal) {
  const std::string config = writeConfig({{"name", "missing"},
                                          {"algorithms", {"reference", "notAnAlgorithm"}},
                                          {"datasets", {"noSuchDataset"}},
                                          {"sizes", {8}}});
  const ChildResult r = matrix(config);
  ASSERT_TRUE(r.ok()) << r.outputTail;
  EXPECT_NE(r.outputTail.find("make datasets"), std::string::npos) << r.outputTail;
  const json j = readJson(path("raw/missing/reference/noSuchDataset/8.json"));
  EXPECT_EQ(j["status"], "skipped");
  EXPECT_NE(j["reason"].get<std::string>().find("make datasets"), std::string::npos);
  EXPECT_EQ(readJson(path("raw/missing/notAnAlgorithm/noSuchDataset/8.json"))["status"], "skipped");
}

TEST_F(HarnessTest, TinyMatrixWritesEveryFieldAndARerunSkipsDoneCells) {
  const std::string config = writeConfig({{"name", "smoke"},
                                          {"algorithms", {"all"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-6-tet5"}}}},
                                          {"sizes", {32}},
                                          {"integrator", "psi1024"},
                                          {"repeat", 2},
                                          {"timeLimitSeconds", 120}});
  const ChildResult first = matrix(config);
  ASSERT_TRUE(first.ok()) << first.outputTail;
  const MatrixConfig parsed = loadMatrixConfig(config, "");
  const auto cells = expandCells(parsed, path("raw"));
  ASSERT_GE(cells.size(), 1u);
  const json baseline = readJson(path("raw/smoke/_baseline/cube.json"));
  EXPECT_EQ(baseline["status"], "ok");
  EXPECT_TRUE(baseline["loadOnly"].get<bool>());
  const std::uint64_t baseRss = baseline["rss"]["peakBytes"].get<std::uint64_t>();
  EXPECT_GT(baseRss, 0u);
  for (const auto& cell : cells) {
    SCOPED_TRACE(cell.key);
    const json j = readJson(cell.resultPath);
    ASSERT_EQ(j["status"], "ok") << j.dump(2);
    EXPECT_EQ(j["algorithm"], cell.run.algorithm);
    EXPECT_EQ(j["dataset"], "cube");
    EXPECT_FALSE(j["displayName"].get<std::string>().empty());
    EXPECT_EQ(j["integrator"], "psi1024");
    EXPECT_EQ(j["threads"], 1);
    for (const char* k : {"algorithm", "dataset", "options", "mesh", "size", "integrator", "threads", "repeat",
                          "counters", "tf", "dir", "up", "center", "viewWidth"})
      EXPECT_TRUE(j["parameters"].contains(k)) << k;
    EXPECT_EQ(j["parameters"]["size"], "32x32");
    EXPECT_EQ(j["view"]["imageWidth"], 32);
    EXPECT_GE(j["prepareSeconds"].get<double>(), 0.0);
    const json& t = j["renderSeconds"];
    ASSERT_EQ(t["all"].size(), 2u);
    EXPECT_GT(t["min"].get<double>(), 0.0);
    EXPECT_LE(t["min"].get<double>(), t["median"].get<double>());
    EXPECT_GT(j["heap"]["peakBytes"].get<std::uint64_t>(), 0u);
    EXPECT_FALSE(j["heap"]["structures"].empty());
    EXPECT_GE(j["heap"]["peakBytes"].get<std::uint64_t>(), j["heapAfterPrepareBytes"].get<std::uint64_t>());
    EXPECT_TRUE(j["memory"]["structures"].is_array());
    EXPECT_EQ(j["imageBytes"].get<std::uint64_t>(), 32u * 32u * 4u * sizeof(float));
    for (const char* k : {"rays", "cellSteps", "segments", "facesCreated", "faceCreationHistogram",
                          "degenerateEvents", "unresolvedPixels", "nanPixels"})
      EXPECT_TRUE(j["frame"].contains(k)) << k;
    EXPECT_GT(j["frame"]["rays"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(j["mesh"]["cells"].get<std::uint64_t>(), 6u * 6u * 6u * 5u);
    // Counters: numbers only when the machine has them, never zeros in their place.
    EXPECT_EQ(j["counters_available"], j["counters"]["available"]);
    if (!j["counters_available"].get<bool>()) {
      EXPECT_FALSE(j["counters"].contains("events"));
      EXPECT_FALSE(j["counters"]["reason"].get<std::string>().empty());
    } else {
      EXPECT_GT(j["counters"]["events"].value("instructions", 1u), 0u);
    }
    for (const char* k : {"gitSha", "compiler", "flags", "cpu", "buildType", "build"})
      EXPECT_FALSE(j["context"][k].get<std::string>().empty()) << k;
    EXPECT_GT(j["rss"]["peakBytes"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(j["rss"]["baselinePeakBytes"].get<std::uint64_t>(), baseRss);
    EXPECT_EQ(j["rss"]["aboveBaselineBytes"].get<std::uint64_t>(),
              std::max<std::uint64_t>(j["rss"]["peakBytes"].get<std::uint64_t>(), baseRss) - baseRss);
    EXPECT_EQ(j["cell"]["key"], cell.key);
    EXPECT_EQ(j["child"]["exitCode"], 0);
  }
  const auto stamp = fs::last_write_time(cells[0].resultPath);
  const ChildResult second = matrix(config);
  ASSERT_TRUE(second.ok());
  EXPECT_NE(second.outputTail.find(std::to_string(cells.size()) + " already done"), std::string::npos)
      << second.outputTail;
  EXPECT_EQ(fs::last_write_time(cells[0].resultPath), stamp);
  const ChildResult forced = matrix(config, {"--force", "--only", cells[0].key});
  ASSERT_TRUE(forced.ok());
  EXPECT_NE(forced.outputTail.find("1 to run"), std::string::npos) << forced.outputTail;
}

TEST(PerfCounters, ReportCarriesNumbersOnlyWhenAvailable) {
  PerfCounters counters;
  counters.start();
  volatile double x = 0;
  for (int i = 0; i < 1000000; ++i) x = x + i;
  counters.stop();
  const json j = counters.report(1);
  if (!counters.available()) {
    EXPECT_FALSE(j["available"].get<bool>());
    EXPECT_FALSE(j.contains("events"));
    EXPECT_FALSE(j["reason"].get<std::string>().empty());
  } else if (j["available"].get<bool>()) {
    EXPECT_GT(j["events"].value("instructions", std::uint64_t(1)), 0u);
  }
}

TEST_F(HarnessTest, CacheSimulatorOutputIsParsed) {
  std::ofstream(path("cg.out")) << "version: 1\ndesc: D1 cache: 32768 B, 64 B, 8-way associative\n"
                                   "events: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw\nsummary: 0\n"
                                   "totals: 1000 400 100 1 20 5 1 4 2\n";
  const json j = parseCacheSimulatorOutput(path("cg.out"));
  EXPECT_EQ(j["events"]["Dr"], 400);
  EXPECT_DOUBLE_EQ(j["l1dReadMissRatio"].get<double>(), 20.0 / 400.0);
  EXPECT_DOUBLE_EQ(j["llReadMissRatio"].get<double>(), 4.0 / 400.0);
}

TEST_F(HarnessTest, CachegrindRunIsLabelledSimulated) {
  if (!fs::exists("/usr/bin/valgrind")) GTEST_SKIP() << "valgrind not installed";
#if UMVR_SANITIZED
  GTEST_SKIP() << "valgrind cannot run AddressSanitizer binaries";
#endif
  const ChildResult r = umvr({"run", "--algorithm", "reference", "--mesh", "builtin:cube-2-tet5", "--size", "8x8",
                              "--repeat", "1", "--counters", "cachegrind", "--out", path("cg.json")});
  ASSERT_TRUE(r.ok()) << r.outputTail;
  const json j = readJson(path("cg.json"));
  const json& sim = j["simulatedCache"];
  EXPECT_TRUE(sim["simulated"].get<bool>());
  EXPECT_GT(sim["events"]["Dr"].get<std::uint64_t>(), 0u);
  EXPECT_LE(sim["events"]["D1mr"].get<std::uint64_t>(), sim["events"]["Dr"].get<std::uint64_t>());
  EXPECT_TRUE(j["timingsUnderValgrind"].get<bool>());
  EXPECT_EQ(j["status"], "ok");
}

}  // namespace
}  // namespace umvr
