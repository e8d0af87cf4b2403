// Bad input (issue 2, item 9): every file of tests/data/bad is rejected with one InputError
// naming it, and the umvr CLI turns bad files and bad options into one line on stderr,
// exit status 2 and no output file.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/mesh_io.h"
#include "common/registry.h"
#include "common/transfer_function.h"

extern char** environ;

namespace umvr {
namespace {

namespace fs = std::filesystem;

fs::path sourceDir() {
  const char* env = std::getenv("UMVR_SOURCE_DIR");
  return env && *env ? fs::path(env) : fs::path(UMVR_SOURCE_DIR_DEFAULT);
}
fs::path badDir() { return sourceDir() / "tests" / "data" / "bad"; }

// Case names: file names up to the first dot (README.md excluded).
std::vector<std::string> corpusCases() {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(badDir(), ec)) {
    const std::string f = e.path().filename().string();
    if (f == "README.md") continue;
    names.insert(f.substr(0, f.find('.')));
  }
  return {names.begin(), names.end()};
}

// Load a case with the loader its files call for.
void loadCase(const std::string& name) {
  const fs::path base = badDir() / name;
  auto has = [&](const std::string& ext) { return fs::exists(base.string() + ext); };
  if (has(".off")) loadOff(base.string() + ".off");
  else if (has(".vtk")) loadVtk(base.string() + ".vtk", "");
  else if (has(".vtu")) loadVtu(base.string() + ".vtu", "");
  else if (has(".node") || has(".ele")) loadTetgen(base.string() + ".node");
  else if (has(".xyz.bin")) loadPlot3d(base.string() + ".xyz.bin", base.string() + ".q.bin", "density", PlotSplit::Tet5);
  else if (has(".tf")) TransferFunction::load(base.string() + ".tf");
  else FAIL() << "case " << name << ": no file with a known extension";
}

class BadFile : public ::testing::TestWithParam<std::string> {};

TEST_P(BadFile, RejectedWithOneLineNamingTheFile) {
  const std::string name = GetParam();
  try {
    loadCase(name);
    ADD_FAILURE() << name << " was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFile, ::testing::ValuesIn(corpusCases()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(BadCorpus, HasTheIssueCases) {
  const auto cases = corpusCases();
  EXPECT_GE(cases.size(), 20u) << "corpus not found under " << badDir();
}

// ---- the CLI ----

struct CliRun {
  int status = -1;
  std::string err, out;
};

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

CliRun runUmvr(const std::vector<std::string>& args) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("umvr_bad_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string errPath = (dir / "stderr.txt").string(), outPath = (dir / "stdout.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all{UMVR_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  CliRun r;
  if (posix_spawn(&pid, UMVR_BIN, &actions, nullptr, argv.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  r.err = readFile(errPath);
  r.out = readFile(outPath);
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = (fs::path(::testing::TempDir()) / ("umvr_bad_cli_out_" + std::to_string(::getpid()) + ".png")).string();
    fs::remove(out_);
  }
  // Exit status 2, exactly one line on stderr (`lines`) containing `needle`, no output image.
  void expectRejected(const std::vector<std::string>& args, const std::string& needle, int lines = 1) {
    const CliRun r = runUmvr(args);
    std::string cmd;
    for (const auto& a : args) cmd += a + " ";
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), lines) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << cmd << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out_)) << cmd;
  }
  std::vector<std::string> render(std::vector<std::string> extra, const std::string& size = "8x8") {
    std::vector<std::string> a{"render", "--algorithm", "reference", "--mesh", "builtin:cube-3-tet5", "--size", size,
                               "--out", out_};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  std::string bad(const std::string& f) { return (badDir() / f).string(); }
  std::string out_;
};

TEST_F(Cli, GoodRenderWritesTheImage) {
  const CliRun r = runUmvr(render({}));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out_));
  fs::remove(out_);
}

TEST_F(Cli, BadMeshFiles) {
  for (const char* f : {"off_truncated.off", "vtk_binary_truncated.vtk", "vtu_truncated.vtu", "vtu_flat_hex.vtu"})
    expectRejected({"render", "--algorithm", "reference", "--mesh", bad(f), "--size", "8x8", "--out", out_}, f);
  for (const char* f : {"vtk_cell_type_5.vtk", "off_absurd_count.off"}) expectRejected({"info", bad(f)}, f);
  expectRejected({"render", "--algorithm", "reference", "--mesh", bad("p3d_q_trailing_garbage.xyz.bin"), "--q",
                  bad("p3d_q_trailing_garbage.q.bin"), "--size", "8x8", "--out", out_},
                 "p3d_q_trailing_garbage.q.bin");
  expectRejected({"info", bad("tetgen_index_out_of_range.node")}, "tetgen_index_out_of_range.ele");
  expectRejected({"info", bad("no_such_file.off")}, "no_such_file.off");
}

TEST_F(Cli, BadOptions) {
  expectRejected({"render", "--algorithm", "nosuch", "--mesh", "builtin:cube-3-tet5", "--size", "8x8", "--out", out_},
                 "nosuch");
  expectRejected(render({"--option", "bogus=1"}), "bogus");
  expectRejected(render({}, "0x0"), "--size");
  expectRejected(render({}, "1000000x1000000"), "--size");
  expectRejected(render({"--dir", "1,2"}), "--dir");
  expectRejected(render({"--dir", "0,0,0"}), "dir");
  expectRejected(render({"--tf", bad("tf_unsorted.tf")}), "tf_unsorted.tf");
  expectRejected(render({"--tf", bad("tf_negative_tau.tf")}), "tf_negative_tau.tf");
  expectRejected(render({"--tf", bad("tf_huge_colour.tf")}), "tf_huge_colour.tf");
  expectRejected(render({"--tf", "/no/such/tf.txt"}), "/no/such/tf.txt");
}

// The help lists every registered algorithm's options as the algorithm itself declares them.
TEST_F(Cli, HelpListsEachAlgorithmsOptions) {
  for (const char* command : {"render", "run"}) {
    const CliRun r = runUmvr({command, "--help"});
    EXPECT_EQ(r.status, 0) << r.err;
    for (const AlgorithmEntry& entry : algorithms())
      EXPECT_NE(r.out.find(std::string(entry.key) + ": " + optionSummary(entry)), std::string::npos)
          << command << " --help lacks " << entry.key << "'s options:\n" << r.out;
  }
}

// CLI11's own parse errors (an unknown flag) print its message and a "Run with --help" hint.
TEST_F(Cli, UnknownFlag) { expectRejected(render({"--bogus"}), "--bogus"); }

}  // namespace
}  // namespace umvr
