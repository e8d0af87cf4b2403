// umvr matrix CONFIG.json: the parent of the measured runs (ARCHITECTURE.md §5). Each cell is a
// fresh `umvr run` child; its peak RSS comes from wait4, and a load-only child per dataset is
// the baseline. A cell that crashes, times out, runs out of memory or exits non-zero is
// recorded as failed with the reason and the matrix goes on; results are written atomically
// and a rerun skips the cells that are done. SIGINT/SIGTERM/SIGHUP end the running cell's
// process group and record it as interrupted; a full disk stops the matrix with a summary,
// leaving the cell unrecorded. Exit status: 0 every cell ok or skipped, 1 some failed (now or
// earlier) or the matrix stopped, 2 a bad configuration, 128+N interrupted by signal N.
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <vector>

#include "../algorithms/common/error.h"
#include "../algorithms/common/registry.h"
#include "child_process.h"
#include "commands.h"
#include "cpu_choice.h"
#include "json_report.h"
#include "matrix_config.h"
#include "matrix_eta.h"

namespace umvr {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct MatrixArgs {
  std::string config;
  std::string rawDir = "results/raw";
  std::string manifest = "datasets/manifest.json";
  std::string only;
  bool force = false;
  bool retryFailed = false;
  bool dryRun = false;
  bool rerunContended = false;  // rerun ok cells whose CPU another process shared (contention below)
};

std::string duration(double seconds) {
  const long s = long(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

bool matches(const std::string& pattern, const std::string& key) {
  if (pattern.empty()) return true;
  if (pattern.find_first_of("*?[") == std::string::npos) return key.find(pattern) != std::string::npos;
  return fnmatch(pattern.c_str(), key.c_str(), 0) == 0;
}

// An existing result (null when there is none or it is unreadable).
json readResult(const std::string& path) {
  std::ifstream f(path);
  if (!f) return nullptr;
  try {
    return json::parse(f);
  } catch (const json::exception&) {
    return nullptr;
  }
}

// How much longer than its CPU time the median frame of a one-thread result took on the wall
// clock, as a fraction (0 when it has no frames or ran more threads). A pinned frame that
// another process shared its CPU with waits while that process runs: its wall time grows and
// its CPU time does not. A 1-minute load average taken at the start says neither whether the
// other process used the cell's CPU nor whether it still ran when an hour-long cell ended.
// On the 2-core VM of results/, a memory-heavy render on the other CPU changed a pinned
// frame's time by -4 to +4 % (ARCHITECTURE.md §5), while one on the same CPU doubled it.
double contention(const json& result) {
  if (!result.is_object() || result.value("threads", 0) != 1 || !result.contains("renderSeconds") ||
      !result.contains("renderCpuSeconds"))
    return 0;
  const json& wall = result["renderSeconds"]["all"];
  const json& cpu = result["renderCpuSeconds"]["all"];
  if (!wall.is_array() || !cpu.is_array() || wall.size() != cpu.size() || wall.empty()) return 0;
  std::vector<double> excess;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const double w = wall[i].get<double>(), c = cpu[i].get<double>();
    // A few milliseconds of scheduler noise are not contention, however short the frame.
    excess.push_back(c > 0 ? std::max(0.0, w - c - 0.005) / c : 0.0);
  }
  std::nth_element(excess.begin(), excess.begin() + long(excess.size() / 2), excess.end());
  return excess[excess.size() / 2];
}

// Above this, a result counts as contended: make_tables.py marks it with the same threshold.
constexpr double kContendedAbove = 0.02;

// The render seconds of all of a result's frames (-1 when it has none).
double renderTotal(const json& result) {
  if (!result.contains("renderSeconds") || !result["renderSeconds"].contains("all")) return -1;
  double sum = 0;
  for (const json& s : result["renderSeconds"]["all"])
    if (s.is_number()) sum += s.get<double>();
  return sum;
}

// Why `cell` cannot end in the time limit, by the cells of its algorithm and dataset done
// before it ("" when nothing says so): a smaller image timed out, or its time scaled to this
// image exceeds the limit. Such a cell is recorded as skipped with this reason, and a rerun
// decides again (after a speed-up, or with a longer limit).
std::string overTimeLimit(const MatrixConfig& c, const MatrixCell& cell, const MatrixEta& eta,
                          const std::map<std::string, double>& timedOutPixels) {
  const EtaCell e = etaCellOf(cell);
  const std::string limit = std::to_string(long(c.timeLimitSeconds)) + " s";
  if (const auto t = timedOutPixels.find(e.algorithm + "|" + e.group); t != timedOutPixels.end() && t->second < e.pixels) {
    const long side = std::lround(std::sqrt(t->second));
    return "a smaller image of this algorithm and dataset (" + std::to_string(side) + "^2 pixels) ran past the time limit of " + limit;
  }
  const double seconds = eta.estimateFromSmaller(e);
  if (seconds > c.timeLimitSeconds)
    return "estimated " + std::to_string(long(seconds)) + " s (the render time of this algorithm and dataset's largest smaller image scaled by pixels and frames, plus its loading and preprocessing) exceeds the time limit of " + limit;
  return "";
}

// The status of an existing result ("" when there is none or it is unreadable).
std::string existingStatus(const std::string& path) {
  std::ifstream f(path);
  if (!f) return "";
  try {
    return json::parse(f).value("status", "");
  } catch (const json::exception&) {
    return "";
  }
}

json cellJson(const MatrixConfig& c, const MatrixCell& cell) {
  return {{"config", c.name},
          {"configFile", c.file},
          {"key", cell.key},
          {"algorithm", cell.run.algorithm},
          {"dataset", cell.run.dataset},
          {"size", cell.run.scene.size},
          {"options", cell.run.options},
          {"counters", cell.run.counters},
          {"datasetNote", c.datasets[cell.dataset].note},
          {"standIn", c.datasets[cell.dataset].standIn}};
}

std::vector<std::string> childArgv(const RunArgs& r) {
  std::vector<std::string> argv = {selfExecutable()};
  for (const auto& a : toArgv(r)) argv.push_back(a);
  return argv;
}

// The executable as a path from the working directory where it lies below it: results are
// committed, and the command they record should read the same on every clone.
std::string recordedExecutable(const std::string& path) {
  std::error_code ec;
  const fs::path rel = fs::relative(path, fs::current_path(ec), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return path;
  return rel.string();
}

json childJson(const ChildResult& r, std::vector<std::string> argv) {
  if (!argv.empty()) argv[0] = recordedExecutable(argv[0]);
  return {{"wallSeconds", r.wallSeconds},
          {"exitCode", r.exited ? json(r.exitCode) : json(nullptr)},
          {"signal", r.signal ? json(r.signal) : json(nullptr)},
          {"timedOut", r.timedOut},
          {"argv", argv}};
}

struct Outcome {
  bool ok = false;
  bool interrupted = false;
  std::string diskFull;  // non-empty: the child could not write its result for lack of space
  json result;
};

// The system's words for "the file system refused the bytes" (ENOSPC, EFBIG, EDQUOT).
std::string diskFullLine(const std::string& text) {
  for (const char* s : {"No space left on device", "File too large", "Disk quota exceeded"})
    if (const auto at = text.find(s); at != std::string::npos) {
      const auto from = text.rfind('\n', at), to = text.find('\n', at);
      return text.substr(from == std::string::npos ? 0 : from + 1, to == std::string::npos ? std::string::npos : to - from - 1);
    }
  return "";
}

// Remove the child's scratch files: its result, its log, and whatever it or its valgrind
// wrote under the same prefix (left when it was killed).
void removeScratch(const std::string& scratch) {
  const fs::path dir = fs::path(scratch).parent_path();
  const std::string prefix = fs::path(scratch).filename().string();
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0) fs::remove(it->path(), ec);
}

// Whether `result` was measured by an earlier revision of its cell's algorithm (a result
// without the field predates revisions: revision 1).
bool isOlderRevision(const MatrixCell& cell, const json& result) {
  const AlgorithmEntry* entry = findAlgorithm(cell.run.algorithm);
  return entry != nullptr && result.value("algorithmRevision", 1) != entry->revision;
}

// The peak RSS of a baseline result that can be reused; none when the file is missing, not
// "ok" or lacks the number (then the baseline is measured again).
std::optional<std::uint64_t> reusableBaseline(const std::string& path) {
  std::ifstream f(path);
  if (!f) return std::nullopt;
  try {
    const json j = json::parse(f);
    if (j.value("status", "") == "ok" && j.value("measurementProtocol", 1) == kMeasurementProtocol &&
        j.contains("rss") && j["rss"].is_object() &&
        j["rss"].contains("peakBytes") && j["rss"]["peakBytes"].is_number_unsigned())
      return j["rss"]["peakBytes"].get<std::uint64_t>();
  } catch (const json::exception&) {
  }
  std::cerr << "matrix: " << path << ": not a complete baseline result; measuring it again\n";
  return std::nullopt;
}

// Run one child that writes `run.out`; merge what the parent measured into its result.
Outcome runMeasured(const MatrixConfig& c, RunArgs run, const std::string& resultPath, const json& cell,
                    bool applyMemoryLimit) {
  fs::create_directories(fs::path(resultPath).parent_path());
  const std::string scratch = resultPath + ".child-" + std::to_string(getpid());
  run.out = scratch + ".json";
  const std::string log = scratch + ".log";
  ChildLimits limits;
  // valgrind runs the render 20-100x slower: its cells get ten times the limit.
  limits.timeLimitSeconds = c.timeLimitSeconds * (run.counters == "cachegrind" ? 10 : 1);
  if (applyMemoryLimit) limits.memoryLimitBytes = c.memoryLimitBytes;
  // Probe the CPUs before every cell and the one it ran on after it, even where there is
  // none to choose: the probes' times are the record of how fast the host served the cell,
  // so the tables can flag the cells of a long matrix that ran while the host was slow. The
  // cache probe picks the CPU; the memory and throughput probes record what it cannot see, a
  // host slow to serve memory and a core shared with a busy neighbour (harness/cpu_choice.h:
  // as a chooser the throughput probe did no better).
  const std::vector<int> cpus = allowedCpus();
  const std::vector<double> probe = probeCpus(cpus);
  json cpuChoice = {{"pinned", false}, {"cpus", cpus}, {"probeSeconds", probe},
                    {"memoryProbeSeconds", probeCpus(cpus, 3, ProbeKind::Memory)},
                    {"throughputProbeSeconds", probeCpus(cpus, 3, ProbeKind::Throughput)}};
  if (c.pinFastestCpu && run.threads == 1 && cpus.size() > 1) {
    if (const int k = fastest(probe); k >= 0) {
      limits.cpu = cpus[std::size_t(k)];
      cpuChoice["pinned"] = true;
      cpuChoice["cpu"] = limits.cpu;
    }
  }
  const std::vector<std::string> argv = childArgv(run);
  const ChildResult r = runChild(argv, limits, log);
  const std::vector<int> used = limits.cpu >= 0 ? std::vector<int>{limits.cpu} : cpus;
  cpuChoice["probeSecondsAfter"] = probeCpus(used);
  cpuChoice["memoryProbeSecondsAfter"] = probeCpus(used, 3, ProbeKind::Memory);
  cpuChoice["throughputProbeSecondsAfter"] = probeCpus(used, 3, ProbeKind::Throughput);
  Outcome out;
  out.interrupted = r.interrupted;
  if (!r.ok()) out.diskFull = diskFullLine(r.outputTail);
  json j;
  std::string reason = r.ok() ? "" : r.failureReason(limits);
  if (r.ok()) {
    try {
      std::ifstream f(run.out);
      j = json::parse(f);
    } catch (const json::exception& e) {
      reason = std::string("exit status 0 but no readable result: ") + e.what();
    }
  }
  removeScratch(scratch);
  if (!reason.empty()) {
    j = {{"status", r.interrupted ? "interrupted" : "failed"}, {"reason", reason},
         {"outOfMemory", r.outOfMemory()},
         {"outputTail", r.outputTail},  {"parameters", parametersJson(run)},
         {"context", buildContext()}};
  } else {
    out.ok = true;
  }
  j["cell"] = cell;
  j["child"] = childJson(r, argv);
  j["rss"] = {{"peakBytes", r.peakRssBytes},
              {"source", j.value("peakRssResetAfterLoad", false)
                             ? "wait4 ru_maxrss of the child, from the moment its mesh was loaded"
                             : "wait4 ru_maxrss of the child"}};
  j["limits"] = {{"timeLimitSeconds", limits.timeLimitSeconds}, {"memoryLimitBytes", limits.memoryLimitBytes}};
  j["cpuChoice"] = cpuChoice;
  out.result = std::move(j);
  return out;
}

int runMatrix(const MatrixArgs& a) {
  const MatrixConfig c = loadMatrixConfig(a.config, a.manifest);
  catchInterrupts();
  std::vector<MatrixCell> cells = expandCells(c, a.rawDir);
  std::erase_if(cells, [&](const MatrixCell& cell) { return !matches(a.only, cell.key); });
  for (const auto& d : c.datasets) {
    if (!d.note.empty()) std::cerr << "matrix " << c.name << ": dataset '" << d.name << "': " << d.note << "\n";
    if (!d.missing.empty())
      std::cerr << "matrix " << c.name << ": dataset '" << d.name << "': " << d.missing << " — its cells are skipped\n";
  }

  // Scratch files of an interrupted earlier run (a killed matrix leaves its child's output).
  std::error_code ec;
  if (fs::is_directory(fs::path(a.rawDir) / c.name))
    for (auto it = fs::recursive_directory_iterator(fs::path(a.rawDir) / c.name, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file() && it->path().filename().string().find(".child-") != std::string::npos)
        fs::remove(it->path(), ec);

  // Decide what to run before starting, so that the progress line knows the total.
  std::vector<MatrixCell*> todo;
  std::size_t done = 0, skipped = 0, failedEarlier = 0;
  MatrixEta eta;  // prices the cells left from the ones done, by size, this run's and earlier ones
  std::map<std::string, double> timedOutPixels;  // algorithm + group -> the smallest image that timed out
  auto learn = [&](const MatrixCell& cell, const json& result) {
    if (!result.is_object() || !result.contains("child")) return;
    const EtaCell e = etaCellOf(cell);
    if (result.value("status", "") == "ok") eta.done(e, result["child"].value("wallSeconds", 0.0), renderTotal(result));
    if (result["child"].value("timedOut", false)) {
      double& p = timedOutPixels.try_emplace(e.algorithm + "|" + e.group, e.pixels).first->second;
      p = std::min(p, e.pixels);
    }
  };
  std::size_t contended = 0, oldProtocols = 0, oldRevisions = 0;
  for (auto& cell : cells) {
    const std::string status = existingStatus(cell.resultPath);
    const json result = status == "ok" || status == "failed" ? readResult(cell.resultPath) : json();
    // What an earlier revision of the algorithm took says little about what it takes now.
    if (!(result.is_object() && isOlderRevision(cell, result))) learn(cell, result);
    // Another process on the cell's CPU inflates its times (simulated cache counts are immune to it).
    const bool rerunForContention = status == "ok" && a.rerunContended && cell.run.counters != "cachegrind" &&
                                    contention(result) > kContendedAbove;
    contended += rerunForContention && !a.force;
    // A cell measured the way an older umvr measured is measured again (json_report.h).
    const bool oldProtocol = status == "ok" && cell.run.counters != "cachegrind" && result.is_object() &&
                             result.value("measurementProtocol", 1) != kMeasurementProtocol;
    oldProtocols += oldProtocol && !a.force;
    // A cell measured before the algorithm's last change is measured again (registry.h).
    const bool oldRevision = status == "ok" && result.is_object() && isOlderRevision(cell, result);
    oldRevisions += oldRevision && !a.force;
    const bool isDone = (status == "ok" && !rerunForContention && !oldProtocol && !oldRevision) ||
                        (status == "failed" && !a.retryFailed);
    if (status == "failed" && isDone && !a.force && cell.skipReason.empty()) ++failedEarlier;
    if (!cell.skipReason.empty()) {
      ++skipped;
      if (!a.dryRun && !isDone) {
        fs::create_directories(fs::path(cell.resultPath).parent_path());
        writeFileAtomic(cell.resultPath, json({{"status", "skipped"},
                                               {"reason", cell.skipReason},
                                               {"cell", cellJson(c, cell)},
                                               {"parameters", parametersJson(cell.run)},
                                               {"context", buildContext()}})
                                                 .dump(2) + "\n");
      }
    } else if (isDone && !a.force) {
      ++done;
    } else {
      todo.push_back(&cell);
    }
  }
  std::cerr << "matrix " << c.name << ": " << cells.size() << " cells, " << done << " already done, " << skipped
            << " skipped, " << todo.size() << " to run";
  if (contended > 0) std::cerr << " (" << contended << " of them measured while another process shared their CPU)";
  if (oldProtocols > 0)
    std::cerr << " (" << oldProtocols << " of them measured by an older protocol than " << kMeasurementProtocol << ")";
  if (oldRevisions > 0) std::cerr << " (" << oldRevisions << " of them measured before their algorithm's last change)";
  std::cerr << "\n";
  if (a.dryRun) {
    for (const MatrixCell* cell : todo) std::cerr << "  " << cell->key << "\n";
    return 0;
  }

  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = Clock::now();
  std::size_t finished = 0, failed = 0, skippedOverLimit = 0;
  std::map<std::size_t, std::uint64_t> baselines;  // dataset index -> load-only peak RSS
  std::string stop;  // why the matrix stopped before its end (a full disk)
  // Write a result; when even that fails (the disk is full) stop the matrix.
  auto record = [&](const std::string& path, const json& result) {
    try {
      writeFileAtomic(path, result.dump(2) + "\n");
      return true;
    } catch (const InputError& e) {
      stop = std::string("disk full or results folder not writable: ") + e.what();
      return false;
    }
  };
  auto progress = [&](const std::string& what) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    std::vector<EtaCell> left;
    for (std::size_t k = finished; k < todo.size(); ++k) left.push_back(etaCellOf(*todo[k]));
    const double leftSeconds = eta.remainingSeconds(left);
    const std::string etaText = leftSeconds < 0 ? "?" : duration(leftSeconds);
    std::string line = "[" + std::to_string(finished) + "/" + std::to_string(todo.size()) + "] " + what +
                       "  elapsed " + duration(elapsed) + "  ETA " + etaText;
    if (tty) std::cerr << "\r" << line << "\x1b[K" << std::flush;
    else std::cerr << line << "\n";
  };
  auto report = [&](const std::string& line) {
    if (tty) std::cerr << "\r\x1b[K";
    std::cerr << line << "\n";
  };

  for (MatrixCell* cell : todo) {
    const DatasetSpec& d = c.datasets[cell->dataset];
    // The load-only baseline of this dataset, measured once per matrix run (or reused).
    if (!baselines.count(cell->dataset)) {
      const std::string bPath = baselinePath(c, a.rawDir, d);
      std::uint64_t rss = 0;
      if (const auto reused = a.force ? std::optional<std::uint64_t>() : reusableBaseline(bPath)) {
        rss = *reused;
      } else {
        progress("baseline " + d.name);
        RunArgs b = cell->run;
        b.loadOnly = true;
        b.algorithm.clear();
        b.options.clear();
        b.selftestCrash = false;
        b.selftestSleepSeconds = 0;
        b.counters = "none";
        json cj = {{"config", c.name}, {"key", "_baseline/" + d.name}, {"dataset", d.name}, {"loadOnly", true}};
        Outcome o = runMeasured(c, b, bPath, cj, true);
        if (o.interrupted || !o.diskFull.empty()) {
          stop = o.interrupted ? "" : "disk full: " + o.diskFull;
          break;
        }
        if (!record(bPath, o.result)) break;
        if (o.ok) rss = o.result["rss"]["peakBytes"].get<std::uint64_t>();
        else report("baseline " + d.name + ": FAILED: " + o.result.value("reason", ""));
      }
      baselines[cell->dataset] = rss;
    }
    if (interruptSignal()) break;
    if (const std::string why = c.skipOverTimeLimit ? overTimeLimit(c, *cell, eta, timedOutPixels) : "";
        !why.empty()) {
      if (!record(cell->resultPath, json({{"status", "skipped"},
                                          {"reason", why},
                                          {"cell", cellJson(c, *cell)},
                                          {"parameters", parametersJson(cell->run)},
                                          {"context", buildContext()}})))
        break;
      report(cell->key + ": skipped: " + why);
      ++finished, ++skippedOverLimit;
      continue;
    }
    progress(cell->key);
    const auto cellStart = Clock::now();
    Outcome o = runMeasured(c, cell->run, cell->resultPath, cellJson(c, *cell), cell->run.counters != "cachegrind");
    if (!o.diskFull.empty()) {
      stop = "disk full: " + o.diskFull;  // not recorded as failed: the rerun runs it again
      break;
    }
    const std::uint64_t base = baselines[cell->dataset];
    json& rss = o.result["rss"];
    if (base > 0) {
      const std::uint64_t peak = rss["peakBytes"].get<std::uint64_t>();
      rss["baselinePeakBytes"] = base;
      rss["baselinePath"] = baselinePath(c, a.rawDir, d);
      rss["aboveBaselineBytes"] = peak > base ? peak - base : 0;
    } else {
      rss["baselinePeakBytes"] = nullptr;  // baseline failed: no difference can be given
    }
    if (cell->run.counters == "cachegrind") rss["note"] = "includes valgrind's own memory; not for memory tables";
    // An interrupted measurement of a cell that had a result (a rerun for contention or a
    // new revision) leaves that result: the rerun runs it again either way, and meanwhile
    // the tables keep the cell (an interrupt had cost ZSweep's SPX 8192² its 23-minute result).
    const bool keepEarlier = o.interrupted && existingStatus(cell->resultPath) == "ok";
    if (!keepEarlier && !record(cell->resultPath, o.result)) break;
    eta.done(etaCellOf(*cell), std::chrono::duration<double>(Clock::now() - cellStart).count(),
             o.ok ? renderTotal(o.result) : -1);
    if (o.result.contains("child") && o.result["child"].value("timedOut", false)) learn(*cell, o.result);
    if (o.interrupted) {
      report(cell->key + (keepEarlier ? ": INTERRUPTED (its earlier result kept; a rerun measures it again)"
                                      : ": INTERRUPTED (recorded; a rerun runs it again)"));
      break;
    }
    ++finished;
    if (!o.ok) {
      ++failed;
      report(cell->key + ": FAILED: " + o.result.value("reason", ""));
    }
  }
  if (!todo.empty() && stop.empty() && !interruptSignal()) progress("finished");
  if (tty) std::cerr << "\n";
  std::cerr << "matrix " << c.name << ": " << finished - failed - skippedOverLimit << " ok, " << failed << " failed, "
            << skipped + skippedOverLimit << " skipped, " << done << " already done";
  if (failedEarlier) std::cerr << " (" << failedEarlier << " of them failed earlier; --retry-failed reruns them)";
  std::cerr << "; results under " << (fs::path(a.rawDir) / c.name).string() << "\n";
  const std::size_t notRun = todo.size() - finished;
  if (const int sig = interruptSignal()) {
    std::cerr << "matrix " << c.name << ": interrupted by signal " << sig << " (" << strsignal(sig) << "); " << notRun
              << " cells not finished; a rerun continues\n";
    return 128 + sig;
  }
  if (!stop.empty()) {
    std::cerr << "matrix " << c.name << ": STOPPED: " << stop << "; " << notRun
              << " cells not run or not recorded; free space and rerun to continue\n";
    return 1;
  }
  return failed + failedEarlier > 0 ? 1 : 0;
}

void addMatrixCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<MatrixArgs>();
  CLI::App* app = root.add_subcommand("matrix", "Run a measurement matrix, one child process per cell");
  app->add_option("config", args->config, "Matrix configuration (e.g. harness/quick.json)")->required();
  app->add_option("--raw-dir", args->rawDir, "Where results go (<raw-dir>/<config name>/...)")->capture_default_str();
  app->add_option("--manifest", args->manifest, "Dataset manifest for dataset names")->capture_default_str();
  app->add_option("--only", args->only, "Run only cells whose key (algo/dataset/size) matches: substring or glob");
  app->add_flag("--force", args->force, "Rerun cells that are already done");
  app->add_flag("--retry-failed", args->retryFailed, "Rerun cells recorded as failed");
  app->add_flag("--dry-run", args->dryRun, "List the cells that would run");
  app->add_flag("--rerun-contended", args->rerunContended,
                "Rerun done one-thread cells whose median frame took over 2% longer on the wall clock than on "
                "the CPU (another process shared their CPU; cachegrind cells are kept)");
  commands.emplace_back(app, [args]() { return runMatrix(*args); });
}

const CommandRegistrar kRegistrar(30, "matrix", addMatrixCommand);

}  // namespace
}  // namespace umvr
