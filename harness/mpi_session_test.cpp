// Sort-first rendering over MPI ranks: two local ranks give the image of one process bit for
// bit, for every algorithm, and the result lists each rank's time, memory and work.
#include "mpi_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace umvr {
namespace {

namespace fs = std::filesystem;

TEST(MpiSession, OnlyAnMpiLauncherMakesASession) {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) unsetenv(name);
  EXPECT_FALSE(launchedByMpi());
  EXPECT_EQ(MpiSession::fromEnvironment(), nullptr);
  setenv("PMI_SIZE", "2", 1);
  EXPECT_TRUE(launchedByMpi());
  unsetenv("PMI_SIZE");
}

#ifdef UMVR_HAVE_MPI
std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// mpirun refuses root unless told; CI runs as root. In the sanitizer build the ranks do not
// check for leaks: Open MPI keeps allocations past MPI_Finalize, and umvr's own are checked by
// every other test.
std::string mpirun(int ranks) {
  std::string env = geteuid() == 0 ? "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " : "";
#ifdef UMVR_SANITIZED
  env += "ASAN_OPTIONS=detect_leaks=0 ";
#endif
  return env + "'" UMVR_MPIEXEC "' -np " + std::to_string(ranks) + " --oversubscribe ";
}

class TwoRanks : public ::testing::TestWithParam<std::string> {};

TEST_P(TwoRanks, GiveTheImageOfOneProcess) {
  const std::string algorithm = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("umvr_mpi_test_" + algorithm + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // A U-shaped mesh seen obliquely: rays leave and re-enter it (VF-Ray's deferred pixels).
  const std::string scene = " --algorithm " + algorithm +
                            " --mesh builtin:ushape-6-tet5 --size 41x37 --dir -0.3,-0.4,-1 --integrator psi1024";
  auto render = [&](const std::string& launcher, const std::string& name, int threads) {
    const std::string cmd = launcher + "'" UMVR_EXE "' render" + scene + " --threads " + std::to_string(threads) +
                            " --out '" + (dir / (name + ".pfm")).string() + "' --stats '" +
                            (dir / (name + ".json")).string() + "' 2>'" + (dir / (name + ".log")).string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << readFile(dir / (name + ".log"));
  };
  render("", "one", 1);
  render(mpirun(2), "two", 1);
  render(mpirun(2), "twoThreaded", 2);
  const std::string one = readFile(dir / "one.pfm");
  ASSERT_GT(one.size(), 41u * 37u * 3u);
  EXPECT_EQ(readFile(dir / "two.pfm"), one) << algorithm << ": 2 ranks";
  EXPECT_EQ(readFile(dir / "twoThreaded.pfm"), one) << algorithm << ": 2 ranks x 2 threads";

  const nlohmann::json a = nlohmann::json::parse(readFile(dir / "one.json"));
  const nlohmann::json b = nlohmann::json::parse(readFile(dir / "two.json"));
  EXPECT_FALSE(a.contains("ranks"));
  ASSERT_EQ(b.value("rankCount", 0), 2);
  ASSERT_EQ(b["ranks"].size(), 2u);
  // The ranks claim tiles from one queue, so either may take them all on an image this small;
  // together they claim every piece once and cast every ray once.
  std::uint64_t rays = 0, claimed = 0;
  for (int r = 0; r < 2; ++r) {
    const nlohmann::json& rank = b["ranks"][std::size_t(r)];
    EXPECT_EQ(rank["rank"], r);
    EXPECT_GT(rank["selfPeakRssBytes"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(rank["share"], "queue") << algorithm;
    EXPECT_EQ(rank["framePieces"], b["ranks"][0]["framePieces"]) << algorithm;
    rays += rank["rays"].get<std::uint64_t>();
    claimed += rank["piecesClaimed"].get<std::uint64_t>();
  }
  EXPECT_GE(b["ranks"][0]["framePieces"].get<int>(), 1) << algorithm;
  EXPECT_EQ(claimed, b["ranks"][0]["framePieces"].get<std::uint64_t>()) << algorithm;
  EXPECT_EQ(rays, a["frame"]["rays"].get<std::uint64_t>());
  EXPECT_EQ(b["frame"]["rays"].get<std::uint64_t>(), rays);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryAlgorithm, TwoRanks, ::testing::Values("vfray", "bunyk", "meray", "emeray", "zsweep"),
                         [](const auto& info) { return std::string(info.param); });

// An image larger than one assembly message (the last one partial) comes together whole.
TEST(MpiSession, AnImageOfSeveralMessagesIsAssembledWhole) {
  const fs::path dir = fs::temp_directory_path() / ("umvr_mpi_large_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::size_t pixels = MpiSession::kAssemblyMessageFloats / 4 * 5 / 2;  // 2.5 messages
  const int width = 1000, height = int(pixels / 1000);
  const std::string scene = " --algorithm bunyk --mesh builtin:cube-4-tet5 --integrator psi1024 --size " +
                            std::to_string(width) + "x" + std::to_string(height);
  for (const char* name : {"one", "two"}) {
    const std::string cmd = std::string(name[0] == 't' ? mpirun(2) : "") + "'" UMVR_EXE "' render" + scene +
                            " --out '" + (dir / name).string() + ".pfm' 2>'" + (dir / name).string() + ".log'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << readFile(dir / (std::string(name) + ".log"));
  }
  const std::string one = readFile(dir / "one.pfm");
  ASSERT_GT(one.size(), std::size_t(width) * std::size_t(height) * 3 * sizeof(float));
  // The mesh must show in the last, partial message's rows too (whichever way PFM orders the
  // rows), or a lost last message would go unseen: the first and last rows past two messages.
  const std::size_t rowBytes = std::size_t(width) * 3 * sizeof(float);
  const std::size_t data = one.size() - std::size_t(height) * rowBytes;
  const std::size_t tailRows = std::size_t(height) - 2 * (MpiSession::kAssemblyMessageFloats / 4) / std::size_t(width);
  auto drawn = [&](std::size_t firstRow) {
    for (std::size_t b = data + firstRow * rowBytes; b < data + (firstRow + tailRows) * rowBytes; ++b)
      if (one[b] != 0) return true;
    return false;
  };
  EXPECT_TRUE(drawn(0) && drawn(std::size_t(height) - tailRows)) << "the mesh misses the last message's rows";
  EXPECT_TRUE(readFile(dir / "two.pfm") == one) << "2 ranks differ from one process";
  fs::remove_all(dir);
}

// umvr run under mpirun: one result, written by rank 0, with every rank's timings.
TEST(TwoRanksRun, RecordPerRankTimeAndPeakRss) {
  const fs::path dir = fs::temp_directory_path() / ("umvr_mpi_run_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "r.json").string();
  const std::string cmd = mpirun(2) + "'" UMVR_EXE "' run --algorithm vfray --mesh builtin:cube-4-tet5 --size 32x32 "
                          "--repeat 2 --out '" + out + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json j = nlohmann::json::parse(readFile(out));
  ASSERT_EQ(j["ranks"].size(), 2u);
  for (const auto& rank : j["ranks"]) {
    EXPECT_EQ(rank["renderSeconds"]["all"].size(), 2u);
    EXPECT_GT(rank["selfPeakRssBytes"].get<std::uint64_t>(), 0u);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "only rank 0 writes";
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace umvr
