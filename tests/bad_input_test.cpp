// Bad input (issue 2, item 9): every file of tests/data/bad is rejected with one InputError
// naming it, and the umvr CLI turns bad files and bad options into one line on stderr,
// exit status 2 and no output file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/image.h"
#include "common/mesh_io.h"
#include "common/registry.h"
#include "common/transfer_function.h"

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
    for (unsigned char c : msg) EXPECT_GE(c, 0x20) << "a raw control byte in: " << msg;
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

// Run umvr; `fileSizeLimit` > 0 runs it under RLIMIT_FSIZE with SIGXFSZ ignored, so that a
// write beyond the limit fails with EFBIG as it would with ENOSPC on a full disk (no root,
// no mount needed, the same on every CI machine).
CliRun runUmvr(const std::vector<std::string>& args, rlim_t fileSizeLimit = 0) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("umvr_bad_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string errPath = (dir / "stderr.txt").string(), outPath = (dir / "stdout.txt").string();
  std::vector<std::string> all{UMVR_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  CliRun r;
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    if (fileSizeLimit) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit rl{fileSizeLimit, fileSizeLimit};
      setrlimit(RLIMIT_FSIZE, &rl);
    }
    execv(UMVR_BIN, argv.data());
    _exit(127);
  }
  if (pid > 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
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

// Every malformed .vtu of the corpus (VTK's reader sees most of them): one line naming the
// file, exit status 2, no image.
TEST_F(Cli, EveryBadVtuIsRefused) {
  int cases = 0;
  for (const std::string& name : corpusCases()) {
    const std::string f = name + ".vtu";
    if (!fs::exists(badDir() / f)) continue;
    expectRejected({"render", "--algorithm", "vfray", "--mesh", bad(f), "--size", "8x8", "--out", out_}, f);
    ++cases;
  }
  EXPECT_GE(cases, 20) << "the .vtu cases of " << badDir();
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

// Issue 16: full disk, exit codes, error text, raw bytes, misleading refusals.

TEST_F(Cli, BareUmvrPrintsItsHelpAndFails) {
  const CliRun r = runUmvr({});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("render"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no command given"), std::string::npos) << r.err;
}

// `umvr info` takes a dataset name as render and run do: an unknown one is refused with the
// list of datasets (it used to be read as a file name).
TEST_F(Cli, InfoTakesADatasetName) {
  const CliRun r = runUmvr({"info", "nosuchdataset"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no dataset of that name"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blunt"), std::string::npos) << r.err;
}

TEST_F(Cli, FullDiskLeavesNoImageAndSaysWhy) {
  const fs::path dir = fs::path(out_).parent_path();
  for (const char* ext : {".png", ".exr", ".pfm"}) {
    const std::string img = (dir / ("umvr_full_" + std::to_string(::getpid()) + ext)).string();
    const CliRun r = runUmvr({"render", "--algorithm", "reference", "--mesh", "builtin:cube-3-tet5", "--size", "128x128",
                              "--out", img},
                             400);  // room for the one-line message on stderr, not for the image
    EXPECT_EQ(r.status, 2) << ext << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write image: File too large"), std::string::npos) << ext << ": " << r.err;
    EXPECT_FALSE(fs::exists(img)) << ext;
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-" + std::to_string(::getpid())), std::string::npos) << e.path();
}

TEST_F(Cli, OutputNamingADirectoryIsRefusedBeforeRendering) {
  // Each directory carries its option's extension, so that only being a directory is wrong.
  const std::string dOut = out_ + ".d.png", dStats = out_ + ".d.json";
  fs::create_directories(dOut);
  fs::create_directories(dStats);
  for (const char* option : {"--out", "--stats"}) {
    std::vector<std::string> args = render({});
    const std::string d = std::string(option) == "--out" ? dOut : dStats;
    if (std::string(option) == "--out") args[8] = d;
    else args.insert(args.end(), {"--stats", d});
    const CliRun r = runUmvr(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(std::string(option) + ": " + d + " is a directory"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out_));
  }
  const CliRun run = runUmvr({"run", "--algorithm", "reference", "--mesh", "builtin:cube-3-tet5", "--out", dStats});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err.find("Success"), std::string::npos) << run.err;
  fs::remove_all(dOut);
  fs::remove_all(dStats);
}

// The image and its statistics are one result: no image without them.
TEST_F(Cli, UnwritableStatsTakeTheImageWithThem) {
  const std::string pfm = out_ + ".pfm", stats = out_ + ".json";
  const CliRun r = runUmvr({"render", "--algorithm", "reference", "--mesh", "builtin:cube-3-tet5", "--size", "8x8",
                            "--out", pfm, "--stats", stats},
                           1200);  // the 8x8 PFM (783 bytes) fits, its statistics do not
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(stats + ": cannot write file: File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(pfm));
  EXPECT_FALSE(fs::exists(stats));
}

TEST_F(Cli, FileBytesInMessagesAreEscaped) {
  const CliRun r = runUmvr({"info", bad("vtk_escape_in_format.vtk")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("BIN\\x1b[2J\\x00ARY"), std::string::npos) << r.err;
}

class CliFiles : public Cli {
 protected:
  std::string file(const std::string& name, const std::string& bytes) {
    const std::string p = out_ + "." + name;
    std::ofstream(p, std::ios::binary) << bytes;
    files_.push_back(p);
    return p;
  }
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
    fs::remove(out_);
  }
  std::vector<std::string> files_;
};

TEST_F(CliFiles, ByteOrderMarkAndUnderflowAreRead) {
  const std::string tet = "4 1\n0 0 0 0\n1 0 0 1e-400\n0 1 0 1\n0 0 1 0.5\n0 1 2 3\n";
  const std::string off = file("bom.off", "\xEF\xBB\xBFOFF\n" + tet);
  const std::string tf = file("bom.tf", "\xEF\xBB\xBF" "0 1 0 0 1\n1 0 0 1 2\n");
  const CliRun r = runUmvr({"render", "--algorithm", "reference", "--mesh", off, "--tf", tf, "--size", "8x8",
                            "--out", out_});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("note: " + off + ":4: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("below the smallest double"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out_));
}

TEST_F(CliFiles, HugeBoundsAreBlamedOnTheMeshNotOnWidth) {
  const std::string off = file("huge.off", "OFF\n4 1\n-1.7e308 0 0 0\n1.7e308 0 0 1\n0 1 0 1\n0 0 1 0\n0 1 2 3\n");
  const CliRun r = runUmvr({"render", "--algorithm", "reference", "--mesh", off, "--size", "8x8", "--out", out_});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find("--width: must be"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too large to fit a view"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(Cli, ExtremeDirectionsAreDirections) {
  for (const char* dir : {"1e200,1e200,0", "1e-200,0,-1e-200", "1e-400,0,-1"}) {
    const CliRun r = runUmvr(render({"--dir", dir}));
    EXPECT_EQ(r.status, 0) << dir << ": " << r.err;
    fs::remove(out_);
  }
  EXPECT_NE(runUmvr(render({"--dir", "1e-400,0,-1"})).err.find("note: --dir: 1e-400"), std::string::npos);
}

TEST_F(Cli, BackgroundMakesAnOpaqueImage) {
  const std::string exr = out_ + ".exr";
  const CliRun r = runUmvr({"render", "--algorithm", "reference", "--mesh", "builtin:cube-3-tet5", "--size", "8x8",
                            "--width", "10", "--background", "1,0.5,0", "--out", exr});
  ASSERT_EQ(r.status, 0) << r.err;
  const Image img = Image::read(exr);
  fs::remove(exr);
  const float* corner = img.pixel(0, 0);  // outside the cube: the background
  EXPECT_FLOAT_EQ(corner[0], 1.0f);
  EXPECT_FLOAT_EQ(corner[1], 0.5f);
  EXPECT_FLOAT_EQ(corner[3], 1.0f);
  expectRejected(render({"--background", "2,0,0"}), "--background");
}

// CLI11's own parse errors (an unknown flag) print its message and a "Run with --help" hint.
TEST_F(Cli, UnknownFlag) { expectRejected(render({"--bogus"}), "--bogus"); }

}  // namespace
}  // namespace umvr
