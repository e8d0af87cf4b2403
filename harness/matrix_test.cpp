// Trust tests for the measurement harness (ARCHITECTURE.md §5): the parent's wait4 peak RSS and the
// heap counter see a known allocation; crashing and timed-out children are recorded as
// failed while the matrix goes on; a tiny matrix writes every field and a rerun skips it.
// Failures are loud (issue 16): exit codes, validated configurations, no orphan processes
// after a time-out or a kill, out of memory and a full disk named as such.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../algorithms/common/registry.h"
#include "cachegrind.h"
#include "child_process.h"
#include "cpu_choice.h"
#include "json_report.h"
#include "matrix_config.h"
#include "perf_counters.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Processes whose command line (arguments joined by NUL) contains `needle`, this one excluded.
int processesWith(const std::string& needle) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(getpid())) continue;
    const std::string cmd = readText((e.path() / "cmdline").string());
    n += cmd.find(needle) != std::string::npos;
  }
  return n;
}

// Start argv with stdout+stderr to `log`; `fileSizeLimit` > 0: RLIMIT_FSIZE with SIGXFSZ
// ignored, so that writes beyond it fail with EFBIG as on a full disk.
pid_t spawnProcess(const std::vector<std::string>& argv, const std::string& log, rlim_t fileSizeLimit = 0) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    if (fileSizeLimit) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit rl{fileSizeLimit, fileSizeLimit};
      setrlimit(RLIMIT_FSIZE, &rl);
    }
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  return pid;
}

pid_t spawnUmvr(std::vector<std::string> args, const std::string& log, rlim_t fileSizeLimit = 0) {
  args.insert(args.begin(), UMVR_EXE);
  return spawnProcess(args, log, fileSizeLimit);
}

// Exit status, or 128 + the signal.
int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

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

// A peak set before the reset (a loader's transient buffers) is forgotten; one set after it
// counts. Pages from mmap leave the resident set at munmap, whatever the allocator does.
TEST(ResetPeakRss, ForgetsThePeakBeforeItAndCountsTheOneAfter) {
  const std::size_t bytes = 256u << 20;
  auto touch = [&]() {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    EXPECT_NE(p, MAP_FAILED);
    if (p == MAP_FAILED) return;
    for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(p)[i] = 1;
    ::munmap(p, bytes);
  };
  touch();
  const std::uint64_t before = selfPeakRssBytes();
  ASSERT_TRUE(resetPeakRss()) << "this kernel does not reset the peak (/proc/self/clear_refs)";
  const std::uint64_t reset = selfPeakRssBytes();
  EXPECT_LT(reset + bytes / 2, before) << "the transient's peak was kept";
  touch();
  EXPECT_GT(selfPeakRssBytes(), reset + bytes / 2) << "the peak after the reset was not counted";
}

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
#if UMVR_SANITIZED
  // AddressSanitizer touches one shadow byte per 8 bytes it poisons: 1/8 more resident memory.
  EXPECT_NEAR(rssDelta, 1.125 * double(bytes), 0.03 * double(bytes));
#else
  EXPECT_NEAR(rssDelta, double(bytes), 0.03 * double(bytes));
#endif
  const json j = readJson(path("some.json"));
  EXPECT_EQ(j["heap"]["peakBytes"].get<std::uint64_t>(), bytes);
  EXPECT_EQ(j["heap"]["structures"]["selftest"]["peakBytes"].get<std::uint64_t>(), bytes);
}

// A forked child maps what its parent holds resident until it execs, and exec keeps that
// copy's high-water mark in the child's ru_maxrss: a parent holding a large buffer lifts the
// peak of every child it starts. The memory probe's 64 MiB cycle (cpu_choice.h), kept alive
// across cells at stop 20, put every matrix cell's peak at 69 MB or more (ZSweep Blunt 512²:
// 56 MB on its own). So the probe frees its cycle, and a cell measured after it reads its own
// peak. A peak the parent had and no longer holds does not pass on.
TEST_F(HarnessTest, ChildPeakRssIsNotWhatTheParentHeld) {
#if UMVR_SANITIZED
  GTEST_SKIP() << "AddressSanitizer keeps freed memory resident in its quarantine, so here the parent does hold it";
#endif
  const auto residentBytes = [] {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::uint64_t(::sysconf(_SC_PAGESIZE));
  };
  auto childPeak = [&](const std::string& out) {
    const ChildResult r = umvr({"run", "--mesh", "builtin:cube-2-tet5", "--load-only", "--out", path(out)});
    EXPECT_TRUE(r.ok()) << r.outputTail;
    return r.peakRssBytes;
  };
  const std::uint64_t alone = childPeak("alone.json");
  const std::uint64_t before = residentBytes();
  probeCpus(allowedCpus(), 1, ProbeKind::Memory);
  EXPECT_LT(residentBytes(), before + (16u << 20)) << "the probe's cycle is still resident";
  const std::size_t bytes = 256u << 20;
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(p, MAP_FAILED);
  for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(p)[i] = 1;
  ::munmap(p, bytes);
  ASSERT_GT(selfPeakRssBytes(), bytes);
  EXPECT_LT(childPeak("after.json"), alone + (16u << 20)) << "the child's peak carries the parent's";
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
  EXPECT_EQ(r.exitCode, 1) << "failed cells must fail the matrix\n" << r.outputTail;
  EXPECT_NE(r.outputTail.find("1 ok, 2 failed"), std::string::npos) << r.outputTail;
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

// A cell of an algorithm and dataset whose smaller image ran past the time limit is not run:
// it is recorded as skipped with the reason, and the cells of other images before it ran.
TEST_F(HarnessTest, CellsThatCannotEndInTheTimeLimitAreSkippedWithTheReason) {
  const std::string config = writeConfig({{"name", "limit"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-3-tet5"}}}},
                                          {"sizes", {8, 16, 24}},
                                          {"repeat", 1},
                                          {"timeLimitSeconds", 3},
                                          {"skipOverTimeLimit", true},
                                          {"selftest", {{"sleepAtSize", "16x16"}}}});
  const ChildResult r = matrix(config);
  EXPECT_EQ(r.exitCode, 1) << r.outputTail;
  EXPECT_NE(r.outputTail.find("1 ok, 1 failed, 1 skipped"), std::string::npos) << r.outputTail;
  EXPECT_EQ(readJson(path("raw/limit/reference/cube/8.json"))["status"], "ok");
  EXPECT_TRUE(readJson(path("raw/limit/reference/cube/16.json"))["child"]["timedOut"].get<bool>());
  const json skipped = readJson(path("raw/limit/reference/cube/24.json"));
  EXPECT_EQ(skipped["status"], "skipped");
  EXPECT_NE(skipped["reason"].get<std::string>().find("16^2 pixels) ran past the time limit of 3 s"), std::string::npos)
      << skipped["reason"];
}

// Cells run size by size (every dataset's 512^2 before any 1024^2), the cachegrind cells last
// (their counts do not depend on the load), and repeatBySize sets the repeats of the big images.
TEST_F(HarnessTest, CellsRunSizeBySizeWithTheirRepeats) {
  const std::string config = writeConfig({{"name", "order"},
                                          {"algorithms", {"reference", "vfray"}},
                                          {"datasets", {{{"name", "a"}, {"mesh", "builtin:cube-2-tet5"}},
                                                        {{"name", "b"}, {"mesh", "builtin:cube-3-tet5"}}}},
                                          {"sizes", {8, 16}},
                                          {"cachegrindSizes", {8, 4}},
                                          {"cachegrindAlgorithms", {"vfray"}},
                                          {"repeat", 3},
                                          {"repeatBySize", {{"16", 1}}}});
  std::vector<std::string> keys;
  std::vector<int> repeats;
  for (const MatrixCell& cell : expandCells(loadMatrixConfig(config, ""), path("raw")))
    keys.push_back(cell.key), repeats.push_back(cell.run.repeat);
  const std::vector<std::string> expected = {
      "reference/a/8", "vfray/a/8", "reference/b/8", "vfray/b/8", "reference/a/16", "vfray/a/16",
      "reference/b/16", "vfray/b/16", "vfray/a/8-cachegrind", "vfray/b/8-cachegrind", "vfray/a/4-cachegrind",
      "vfray/b/4-cachegrind"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(repeats, (std::vector<int>{3, 3, 3, 3, 1, 1, 1, 1, 1, 1, 1, 1}));
}

// statisticsSizes adds a statistics frame to the plain cells of those sizes only (never to a
// cachegrind cell, whose counts must be of the timed frames alone).
TEST_F(HarnessTest, StatisticsFramesOnlyAtTheirSizes) {
  const std::string config = writeConfig({{"name", "stats"},
                                          {"algorithms", {"vfray"}},
                                          {"datasets", {{{"name", "a"}, {"mesh", "builtin:cube-2-tet5"}}}},
                                          {"sizes", {8, 16}},
                                          {"cachegrindSizes", {8}},
                                          {"statisticsSizes", {8}}});
  std::vector<std::pair<std::string, bool>> cells;
  for (const MatrixCell& cell : expandCells(loadMatrixConfig(config, ""), path("raw")))
    cells.emplace_back(cell.key, cell.run.statistics);
  const std::vector<std::pair<std::string, bool>> expected = {
      {"vfray/a/8", true}, {"vfray/a/16", false}, {"vfray/a/8-cachegrind", false}};
  EXPECT_EQ(cells, expected);
}

// `umvr run --statistics`: VF-Ray's histogram comes from one more frame, untimed; without the
// flag no frame counts it. Either way the timed frames and their work are the same.
TEST_F(HarnessTest, StatisticsFrameGivesTheHistogramOutsideTheTimedFrames) {
  auto run = [&](bool statistics) {
    std::vector<std::string> args = {"run", "--algorithm", "vfray", "--mesh", "builtin:cube-3-tet5", "--size", "24x24",
                                     "--repeat", "2", "--counters", "none", "--out", path("s.json")};
    if (statistics) args.push_back("--statistics");
    const ChildResult r = umvr(args);
    EXPECT_EQ(r.exitCode, 0) << r.outputTail;
    return readJson(path("s.json"));
  };
  const json off = run(false), on = run(true);
  EXPECT_FALSE(off["statisticsFrame"].get<bool>());
  EXPECT_TRUE(on["statisticsFrame"].get<bool>());
  EXPECT_TRUE(off["frame"]["faceCreationHistogram"].empty());
  const json& h = on["frame"]["faceCreationHistogram"];
  ASSERT_FALSE(h.empty());
  std::uint64_t weighted = 0;
  for (std::size_t k = 0; k < h.size(); ++k) weighted += k * h[k].get<std::uint64_t>();
  EXPECT_EQ(weighted, on["frame"]["facesCreated"].get<std::uint64_t>());
  EXPECT_EQ(on["frame"]["cellSteps"], off["frame"]["cellSteps"]);
  EXPECT_EQ(on["renderSeconds"]["all"].size(), 2u);
  EXPECT_EQ(on["parameters"]["statistics"], true);
  // A renderer without costly statistics renders no extra frame and says so.
  const ChildResult r = umvr({"run", "--algorithm", "bunyk", "--mesh", "builtin:cube-3-tet5", "--size", "24x24",
                              "--repeat", "1", "--counters", "none", "--statistics", "--out", path("b.json")});
  ASSERT_EQ(r.exitCode, 0) << r.outputTail;
  EXPECT_FALSE(readJson(path("b.json"))["statisticsFrame"].get<bool>());
}

TEST_F(HarnessTest, NonZeroExitKeepsTheChildsMessage) {
  const std::string config = writeConfig({{"name", "bad"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-3-tet5"}}}},
                                          {"options", {{"reference", {{"noSuchOption=1"}}}}},
                                          {"sizes", {8}},
                                          {"repeat", 1}});
  EXPECT_EQ(matrix(config).exitCode, 1);
  const json j = readJson(path("raw/bad/reference/cube/8-noSuchOption-1.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["reason"].get<std::string>().find("exit status 2"), std::string::npos) << j["reason"];
  EXPECT_NE(j["reason"].get<std::string>().find("noSuchOption"), std::string::npos) << j["reason"];
}

// A dataset the manifest knows but that is not built is skipped with how to build it; a
// misspelt dataset or algorithm is a configuration error naming it (exit 2, nothing written).
TEST_F(HarnessTest, UnbuiltDatasetIsSkippedAndMisspeltNamesAreErrors) {
  std::ofstream(path("manifest.json")) << R"({"datasets": [{"name": "blunt"}, {"name": "spx"}]})";
  auto run = [&](const json& config) {
    return umvr({"matrix", writeConfig(config), "--raw-dir", path("raw"), "--manifest", path("manifest.json")});
  };
  const ChildResult r = run({{"name", "missing"}, {"algorithms", {"reference"}}, {"datasets", {"blunt"}}, {"sizes", {8}}});
  EXPECT_EQ(r.exitCode, 0) << r.outputTail;
  EXPECT_NE(r.outputTail.find("make datasets"), std::string::npos) << r.outputTail;
  const json j = readJson(path("raw/missing/reference/blunt/8.json"));
  EXPECT_EQ(j["status"], "skipped");
  EXPECT_NE(j["reason"].get<std::string>().find("make datasets"), std::string::npos);

  const ChildResult typo = run({{"name", "typo"}, {"algorithms", {"reference"}}, {"datasets", {"blnut"}}, {"sizes", {8}}});
  EXPECT_EQ(typo.exitCode, 2) << typo.outputTail;
  EXPECT_NE(typo.outputTail.find("dataset 'blnut': not in"), std::string::npos) << typo.outputTail;
  EXPECT_NE(typo.outputTail.find("known: blunt, spx"), std::string::npos) << typo.outputTail;
  EXPECT_EQ(typo.outputTail.find("make datasets"), std::string::npos) << typo.outputTail;
  const ChildResult algo =
      run({{"name", "algo"}, {"algorithms", {"reference", "vfary"}}, {"datasets", {"blunt"}}, {"sizes", {8}}});
  EXPECT_EQ(algo.exitCode, 2) << algo.outputTail;
  EXPECT_NE(algo.outputTail.find("unknown algorithm 'vfary'"), std::string::npos) << algo.outputTail;
  EXPECT_FALSE(fs::exists(path("raw/typo")));
  EXPECT_FALSE(fs::exists(path("raw/algo")));
}

// Every field of a configuration is checked, with a message naming it, before anything runs.
TEST_F(HarnessTest, ConfigurationFieldsAreValidated) {
  const json good = {{"name", "v"},
                     {"algorithms", {"reference"}},
                     {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}}}},
                     {"sizes", {8}}};
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"timeLimitSeconds", 0}}, "'timeLimitSeconds'"},
      {{{"timeLimitSeconds", -5}}, "'timeLimitSeconds'"},
      {{{"memoryLimitBytes", -1}}, "'memoryLimitBytes'"},
      {{{"memoryLimitBytes", 1.5}}, "'memoryLimitBytes'"},
      {{{"sizes", {4294967312ull}}}, "size 4294967312"},
      {{{"sizes", {0}}}, "size 0"},
      {{{"threads", 0}}, "'threads'"},
      {{{"repeat", "3"}}, "'repeat'"},
      {{{"integrator", "simpson"}}, "integrator"},
      {{{"datasets", {{{"name", "../../x"}, {"mesh", "builtin:cube-2-tet5"}}}}}, "'../../x' is not a folder name"},
      {{{"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}, {"view", {{"width", -1}}}}}}}, "view.width"},
      {{{"options", {{"reference", {"x=1"}}}}}, "options.reference"},
      {{{"options", {{"nosuch", {{}}}}}}, "options.nosuch"},
      {{{"cachegrindAlgorithms", {"nosuch"}}}, "cachegrindAlgorithms"},
      {{{"selftest", {{"crashAt", "8x8"}}}}, "selftest.crashAt"},
      {{{"repeatBySize", {{"16", 1}}}}, "repeatBySize.16: not one of 'sizes'"},
      {{{"statisticsSizes", {16}}}, "statisticsSizes: 16x16 is not one of 'sizes'"},
      {{{"statisticsSizes", "8"}}, "statisticsSizes: expected an array"},
      {{{"repeatBySize", {{"8", 0}}}}, "repeatBySize.8"},
      {{{"repeatBySize", {8, 1}}}, "'repeatBySize'"},
      {{{"skipOverTimeLimit", 1}}, "'skipOverTimeLimit'"},
      {{{"pinFastestCpu", "yes"}}, "'pinFastestCpu'"},
      {{{"name", "a/b"}}, "name"},
  };
  for (const auto& [patch, needle] : cases) {
    json config = good;
    config.update(patch);
    SCOPED_TRACE(patch.dump());
    const std::string file = path("config.json");
    std::ofstream(file) << config.dump(2);
    const ChildResult r = matrix(file);
    EXPECT_EQ(r.exitCode, 2) << r.outputTail;
    EXPECT_NE(r.outputTail.find("config.json: "), std::string::npos) << r.outputTail;
    EXPECT_NE(r.outputTail.find(needle), std::string::npos) << r.outputTail;
    EXPECT_FALSE(fs::exists(path("raw"))) << "a refused configuration wrote results";
    fs::remove_all(path("raw"));
  }
}

// A baseline file without its numbers is measured again instead of ending the matrix.
TEST_F(HarnessTest, IncompleteBaselineIsMeasuredAgain) {
  const std::string config = writeConfig({{"name", "base"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}}}},
                                          {"sizes", {8}},
                                          {"repeat", 1}});
  fs::create_directories(path("raw/base/_baseline"));
  std::ofstream(path("raw/base/_baseline/cube.json")) << R"({"status":"ok"})";
  const ChildResult r = matrix(config);
  EXPECT_EQ(r.exitCode, 0) << r.outputTail;
  EXPECT_NE(r.outputTail.find("not a complete baseline result"), std::string::npos) << r.outputTail;
  EXPECT_GT(readJson(path("raw/base/_baseline/cube.json"))["rss"]["peakBytes"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(readJson(path("raw/base/reference/cube/8.json"))["status"], "ok");
}

// A child's process group dies with a time-out: a grandchild it left in the background too.
TEST_F(HarnessTest, TimeOutKillsTheChildsWholeProcessGroup) {
  const std::string marker = "31." + std::to_string(getpid());
  ChildLimits limits;
  limits.timeLimitSeconds = 0.5;
  const ChildResult r = runChild({"/bin/sh", "-c", "sleep " + marker + " & sleep " + marker + "; wait"}, limits,
                                 path("sh.log"));
  EXPECT_TRUE(r.timedOut);
  // A killed process stays listed until the kernel has torn it down, which a loaded machine
  // may take a moment to do: wait for that, not for the sleeps to end (31 s).
  const std::string sleeper = "sleep" + std::string(1, '\0') + marker;
  for (int k = 0; k < 100 && processesWith(sleeper) > 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(processesWith(sleeper), 0);
}

TEST_F(HarnessTest, MemoryLimitIsReportedAsOutOfMemory) {
#if UMVR_SANITIZED
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS runs";
#endif
  // A 4096² float RGBA image alone is 268 MB: more than the 200 MB of address space allowed.
  const std::string config = writeConfig({{"name", "oom"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}}}},
                                          {"sizes", {4096}},
                                          {"repeat", 1},
                                          {"memoryLimitBytes", 200000000}});
  const ChildResult r = matrix(config);
  EXPECT_EQ(r.exitCode, 1) << r.outputTail;
  const json j = readJson(path("raw/oom/reference/cube/4096.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["reason"].get<std::string>().rfind("out of memory under the memory limit of 200000000 B", 0), 0u)
      << j["reason"];
  EXPECT_TRUE(j["outOfMemory"].get<bool>());
}

// A full disk (here a file-size limit on the matrix and its children) stops the matrix with a
// summary, records nothing half-written, and the rerun finishes it.
TEST_F(HarnessTest, FullDiskStopsTheMatrixAndTheRerunFinishesIt) {
  const std::string config = writeConfig({{"name", "full"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}}}},
                                          {"sizes", {8, 12}},
                                          {"repeat", 1}});
  const int status = waitFor(spawnUmvr({"matrix", config, "--raw-dir", path("raw"), "--manifest", path("none.json")},
                                       path("full.log"), 1500));
  const std::string log = readText(path("full.log"));
  EXPECT_EQ(status, 1) << log;
  EXPECT_NE(log.find("STOPPED: disk full"), std::string::npos) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  for (const auto& e : fs::recursive_directory_iterator(path("raw"))) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << e.path();
    EXPECT_EQ(name.find(".child-"), std::string::npos) << e.path();
  }
  const ChildResult rerun = matrix(config);
  EXPECT_EQ(rerun.exitCode, 0) << rerun.outputTail;
  EXPECT_EQ(readJson(path("raw/full/reference/cube/12.json"))["status"], "ok");
}

// The "done when" of issue 16: a matrix killed in the middle of a cell (SIGTERM: forwarded
// to the cell's group and recorded; SIGKILL: the cell dies with it) leaves no process of it,
// and the rerun finishes the matrix.
TEST_F(HarnessTest, KilledMatrixLeavesNoProcessAndTheRerunFinishes) {
  const std::string config = writeConfig({{"name", "kill"},
                                          {"algorithms", {"reference"}},
                                          {"datasets", {{{"name", "cube"}, {"mesh", "builtin:cube-2-tet5"}}}},
                                          {"sizes", {8, 16}},
                                          {"repeat", 1},
                                          {"timeLimitSeconds", 60},
                                          {"selftest", {{"sleepAtSize", "16x16"}, {"sleepSeconds", 3}}}});
  const std::vector<std::string> args = {"matrix", config, "--raw-dir", path("raw"), "--manifest", path("none.json")};
  for (int sig : {SIGTERM, SIGKILL}) {
    SCOPED_TRACE(sig);
    fs::remove_all(path("raw"));
    const pid_t pid = spawnUmvr(args, path("kill.log"));
    // Wait until the sleeping cell runs (its log exists), then kill the matrix.
    bool running = false;
    for (int i = 0; i < 600 && !running; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::error_code ec;
      if (fs::is_directory(path("raw/kill/reference/cube"), ec))
        for (const auto& e : fs::directory_iterator(path("raw/kill/reference/cube"), ec))
          running |= e.path().filename().string().rfind("16.json.child-", 0) == 0;
    }
    ASSERT_TRUE(running) << readText(path("kill.log"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, sig);
    const int status = waitFor(pid);
    if (sig == SIGTERM) {
      EXPECT_EQ(status, 128 + SIGTERM) << readText(path("kill.log"));
      EXPECT_EQ(readJson(path("raw/kill/reference/cube/16.json"))["status"], "interrupted");
    }
    // No process whose arguments name this test's folder may survive (a second to die).
    int left = 1;
    for (int i = 0; i < 100 && left; ++i) {
      left = processesWith(dir_.string());
      if (left) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(left, 0) << "a process of the killed matrix survived";
    const ChildResult rerun = matrix(config);
    EXPECT_EQ(rerun.exitCode, 0) << rerun.outputTail;
    EXPECT_EQ(readJson(path("raw/kill/reference/cube/16.json"))["status"], "ok");
    EXPECT_NE(rerun.outputTail.find("1 already done"), std::string::npos) << rerun.outputTail;
  }
  // Interrupting the measurement of a cell that has a result (here --force; a rerun for
  // contention or a new revision alike) keeps that result.
  const json before = readJson(path("raw/kill/reference/cube/16.json"));
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  const pid_t pid = spawnUmvr(forced, path("kill.log"));
  bool running = false;
  for (int i = 0; i < 600 && !running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(path("raw/kill/reference/cube"), ec))
      running |= e.path().filename().string().rfind("16.json.child-", 0) == 0;
  }
  ASSERT_TRUE(running) << readText(path("kill.log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  EXPECT_EQ(waitFor(pid), 128 + SIGTERM) << readText(path("kill.log"));
  EXPECT_EQ(readJson(path("raw/kill/reference/cube/16.json")), before) << readText(path("kill.log"));
  EXPECT_NE(readText(path("kill.log")).find("its earlier result kept"), std::string::npos) << readText(path("kill.log"));
}

// `make reproduce-tables` stops at a build error instead of running an old binary.
TEST_F(HarnessTest, ReproduceTablesStopsAtABuildError) {
  if (!fs::exists("/usr/bin/make")) GTEST_SKIP() << "no make";
  const fs::path source = fs::path(UMVR_SOURCE_DIR);
  fs::create_directories(path("build/bin"));
  std::ofstream(path("build/CMakeCache.txt")) << "this is not a CMake cache\n";
  std::ofstream(path("build/bin/umvr")) << "#!/bin/sh\ntouch " << path("ran") << "\n";
  fs::permissions(path("build/bin/umvr"), fs::perms::owner_all);
  const int status = waitFor(spawnProcess({"/usr/bin/make", "-s", "-C", source.string(), "reproduce-tables", "QUICK=1",
                                           "BUILD=" + path("build"), "JOBS=1"},
                                          path("make.log")));
  EXPECT_NE(status, 0) << readText(path("make.log"));
  EXPECT_FALSE(fs::exists(path("ran"))) << "the matrix ran after a failed build\n" << readText(path("make.log"));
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
    EXPECT_GE(j["context"]["loadAverage1m"].get<double>(), 0.0) << "the load when the run started";
    EXPECT_GT(j["rss"]["peakBytes"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(j["rss"]["baselinePeakBytes"].get<std::uint64_t>(), baseRss);
    EXPECT_EQ(j["rss"]["aboveBaselineBytes"].get<std::uint64_t>(),
              std::max<std::uint64_t>(j["rss"]["peakBytes"].get<std::uint64_t>(), baseRss) - baseRss);
    EXPECT_EQ(j["cell"]["key"], cell.key);
    EXPECT_EQ(j["child"]["exitCode"], 0);
    // Where the machine has several CPUs, the cell ran on the one its probe found fastest.
    const std::vector<int> cpus = allowedCpus();
    ASSERT_EQ(j["cpuChoice"]["pinned"].get<bool>(), cpus.size() > 1) << j["cpuChoice"].dump();
    // The host's speed before and after the cell is recorded either way (the tables' drift flag).
    // The host's speed at memory and at issuing instructions is recorded beside it, for the
    // same CPUs.
    const std::vector<double> probe = j["cpuChoice"]["probeSeconds"].get<std::vector<double>>();
    ASSERT_EQ(probe.size(), cpus.size());
    for (double s : probe) EXPECT_GT(s, 0.0);
    for (const char* key : {"probeSecondsAfter", "memoryProbeSecondsAfter", "memoryProbeSeconds",
                            "throughputProbeSeconds", "throughputProbeSecondsAfter"}) {
      const std::vector<double> t = j["cpuChoice"][key].get<std::vector<double>>();
      const bool after = std::string(key).find("After") != std::string::npos;
      ASSERT_EQ(t.size(), after && cpus.size() > 1 ? 1u : cpus.size()) << key;
      for (double s : t) EXPECT_GT(s, 0.0) << key;
    }
    if (cpus.size() > 1) {
      const int chosen = j["cpuChoice"]["cpu"].get<int>();
      EXPECT_EQ(chosen, cpus[std::size_t(fastest(probe))]);
      EXPECT_EQ(j["context"]["cpuAffinity"], json::array({chosen})) << "the child itself saw one CPU";
    } else {
      EXPECT_EQ(j["context"]["cpuAffinity"], json(cpus));
    }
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

  // A cell whose frames waited for their CPU runs again; the others stay. The test's own
  // machine may be busy: every cell's wall times are set from its CPU times, once at 1× and
  // for the one cell at 2×.
  ASSERT_GE(cells.size(), 2u);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    json j = readJson(cells[k].resultPath);
    if (!j.contains("renderSeconds")) continue;
    ASSERT_EQ(j["threads"], 1);
    json& wall = j["renderSeconds"]["all"];
    const json& cpu = j["renderCpuSeconds"]["all"];
    ASSERT_FALSE(wall.empty());
    for (std::size_t i = 0; i < wall.size(); ++i) wall[i] = (k == 1 ? 2 : 1) * cpu[i].get<double>() + (k == 1 ? 0.01 : 0);
    std::ofstream(cells[k].resultPath) << j.dump(2);
  }
  const auto quiet = fs::last_write_time(cells[0].resultPath);
  const auto edited = fs::last_write_time(cells[1].resultPath);
  const ChildResult kept = matrix(config);
  ASSERT_TRUE(kept.ok()) << kept.outputTail;
  EXPECT_NE(kept.outputTail.find("0 to run"), std::string::npos) << "only asked for: " << kept.outputTail;
  const ChildResult rerun = matrix(config, {"--rerun-contended"});
  ASSERT_TRUE(rerun.ok()) << rerun.outputTail;
  EXPECT_NE(rerun.outputTail.find("1 to run (1 of them measured while another process shared their CPU)"),
            std::string::npos)
      << rerun.outputTail;
  // Measured again (on a busy machine the new frames may share their CPU too).
  EXPECT_NE(fs::last_write_time(cells[1].resultPath), edited);
  const json again = readJson(cells[1].resultPath);
  EXPECT_EQ(fs::last_write_time(cells[0].resultPath), quiet);

  // A cell that an older umvr measured, by another protocol, is measured again.
  EXPECT_EQ(again["measurementProtocol"], kMeasurementProtocol);
  EXPECT_EQ(again["peakRssResetAfterLoad"], true);
  json old = readJson(cells[0].resultPath);
  old.erase("measurementProtocol");
  std::ofstream(cells[0].resultPath) << old.dump(2);
  const ChildResult remeasured = matrix(config);
  ASSERT_TRUE(remeasured.ok()) << remeasured.outputTail;
  EXPECT_NE(remeasured.outputTail.find("1 to run (1 of them measured by an older protocol than 2)"), std::string::npos)
      << remeasured.outputTail;
  EXPECT_EQ(readJson(cells[0].resultPath)["measurementProtocol"], kMeasurementProtocol);

  // So is a cell measured before its algorithm last changed (registry.h), cachegrind or not.
  json stale = readJson(cells[0].resultPath);
  const int revision = findAlgorithm(stale["algorithm"].get<std::string>())->revision;
  EXPECT_EQ(stale["algorithmRevision"], revision);
  stale["algorithmRevision"] = revision + 1;
  std::ofstream(cells[0].resultPath) << stale.dump(2);
  const ChildResult revised = matrix(config);
  ASSERT_TRUE(revised.ok()) << revised.outputTail;
  EXPECT_NE(revised.outputTail.find("1 to run (1 of them measured before their algorithm's last change)"),
            std::string::npos)
      << revised.outputTail;
  EXPECT_EQ(readJson(cells[0].resultPath)["algorithmRevision"], revision);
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
                                   "events: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw Bc Bcm Bi Bim\nsummary: 0\n"
                                   "totals: 1000 400 100 1 20 5 1 4 2 80 6 3 1\n";
  const json j = parseCacheSimulatorOutput(path("cg.out"));
  EXPECT_EQ(j["events"]["Dr"], 400);
  EXPECT_EQ(j["events"]["Bim"], 1);
  EXPECT_DOUBLE_EQ(j["branchMispredictRatio"].get<double>(), 6.0 / 80.0);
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
  // Branches are simulated too: some conditional ones, not all of them mispredicted.
  EXPECT_GT(sim["events"]["Bc"].get<std::uint64_t>(), 0u);
  EXPECT_LT(sim["events"]["Bcm"].get<std::uint64_t>(), sim["events"]["Bc"].get<std::uint64_t>());
  EXPECT_GT(sim["branchMispredictRatio"].get<double>(), 0.0);
  EXPECT_TRUE(j["timingsUnderValgrind"].get<bool>());
  EXPECT_EQ(j["status"], "ok");
}

}  // namespace
}  // namespace umvr
