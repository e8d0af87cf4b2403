// umvr run: one measured (algorithm, dataset, resolution, options) in this process, written
// as one JSON object (ARCHITECTURE.md §5). `umvr matrix` runs it as a child and adds the peak RSS
// it reads from wait4; nothing here compares RSS inside the process.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "../algorithms/common/registry.h"
#include "cachegrind.h"
#include "cpu_choice.h"
#include "child_process.h"
#include "commands.h"
#include "dataset_scene.h"
#include "json_report.h"
#include "mpi_session.h"
#include "rank_report.h"
#include "peer_dispatch.h"
#include "perf_counters.h"
#include "run_args.h"
#include "run_result.h"
#include "scene.h"
#include "timed_frame.h"

namespace umvr {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The context says which CPUs the run could use: a matrix cell pinned to one shows it.
nlohmann::json baseResult(const RunArgs& a) {
  nlohmann::json context = buildContext();
  context["cpuAffinity"] = allowedCpus();
  return {{"status", "ok"}, {"parameters", parametersJson(a)}, {"context", context}};
}

// Hidden test mode: allocate a known amount through a CountingResource and touch it, so
// that a test can check the parent's wait4 peak RSS and the heap counter against it.
int selftestAllocate(const RunArgs& a) {
  CountingResource memory;
  std::pmr::memory_resource* res = memory.named("selftest");
  const std::size_t bytes = a.selftestAllocateBytes;
  void* p = bytes ? res->allocate(bytes, 64) : nullptr;
  for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(p)[i] = char(i >> 12);
  nlohmann::json j = baseResult(a);
  j["selftestAllocateBytes"] = bytes;
  j["heap"] = toJson(memory);
  j["selfPeakRssBytes"] = selfPeakRssBytes();
  writeFileAtomic(a.out, j.dump(2) + "\n");
  if (p) res->deallocate(p, bytes, 64);
  return 0;
}

int runOne(const RunArgs& a) {
  if (std::filesystem::path(a.out).extension() != ".json")
    throw InputError("--out: expected a .json file, got '" + a.out + "'");
  if (!a.image.empty() && !isImageExtension(a.image))
    throw InputError("--image: unknown image extension in '" + a.image + "' (png, exr, pfm, tif)");
  checkOutputPath(a.out, "--out");
  if (!a.image.empty()) checkOutputPath(a.image, "--image");
  if (a.selftestAllocate) return selftestAllocate(a);
  if (a.algorithm.empty() && !a.loadOnly) throw InputError("--algorithm: required (" + algorithmList() + ")");
  if (isPeerAlgorithm(a.algorithm) && !a.loadOnly) execPeer(a);

  if (a.counters == "cachegrind") {
    nlohmann::json j = runUnderCacheSimulator(a, a.out + "." + std::to_string(getpid()));
    j["parameters"] = parametersJson(a);  // the outer request, not the inner one
    j["timingsUnderValgrind"] = true;
    writeFileAtomic(a.out, j.dump(2) + "\n");
    std::cerr << a.algorithm << ": simulated L1D read miss ratio "
              << j["simulatedCache"].value("l1dReadMissRatio", 0.0) << "\n";
    return 0;
  }

  // Under mpirun: this rank renders its share of every frame, rank 0 writes the result.
  const std::unique_ptr<MpiSession> mpi = a.loadOnly ? nullptr : MpiSession::fromEnvironment();
  // Validate the algorithm and its options before the mesh is loaded.
  CountingResource memory;  // declared first: it must outlive the renderer's containers
  std::unique_ptr<Renderer> renderer;
  if (!a.loadOnly) {
    renderer = createRenderer(a.algorithm, Options::parse(a.options));
    renderer->setThreads(a.threads);
    if (mpi) renderer->setShare(mpi->share());
  }
  const auto tLoad = Clock::now();
  const Mesh mesh = loadSceneMesh(a.scene);
  const double loadSeconds = secondsSince(tLoad);
  // From here the peak RSS is the mesh kept plus what prepare and the frames add.
  const bool peakRssReset = resetPeakRss();
  nlohmann::json j = baseResult(a);
  j["dataset"] = a.dataset.empty() ? mesh.label : a.dataset;
  j["mesh"] = meshJson(mesh);
  j["loadSeconds"] = loadSeconds;
  j["measurementProtocol"] = kMeasurementProtocol;
  j["peakRssResetAfterLoad"] = peakRssReset;
  if (a.loadOnly) {
    j["loadOnly"] = true;
    j["selfPeakRssBytes"] = selfPeakRssBytes();
    writeFileAtomic(a.out, j.dump(2) + "\n");
    return 0;
  }
  if (a.selftestCrash) {
    // Die of the signal itself, also in sanitizer builds (which would catch it and exit 1).
    std::signal(SIGSEGV, SIG_DFL);
    std::raise(SIGSEGV);
  }
  if (a.selftestSleepSeconds > 0)
    std::this_thread::sleep_for(std::chrono::duration<double>(a.selftestSleepSeconds));
  if (mesh.cellType == CellType::Hex && !renderer->capabilities().hexes)
    throw InputError("--algorithm " + a.algorithm + ": does not render hexahedral meshes");
  const View view = buildView(a.scene, mesh);
  const Integrator integrator = buildIntegrator(a.scene, mesh);

  const auto tPrepare = Clock::now();
  renderer->prepare(mesh, memory);
  const double prepareSeconds = secondsSince(tPrepare);
  const std::uint64_t heapAfterPrepareBytes = memory.currentBytes();

  Image image(view.imageWidth, view.imageHeight);
  std::unique_ptr<PerfCounters> counters;
  if (a.counters == "perf") counters = std::make_unique<PerfCounters>();
  std::vector<double> renderSeconds, renderCpuSeconds, ownRenderSeconds;
  FrameStats stats;
  for (int frame = 0; frame < a.repeat; ++frame) {
    FrameStats frameStats;
    if (counters) counters->start();
    if (a.counters == "valgrind-inside") cacheSimulationStart();
    const double cpu0 = processCpuSeconds();
    double own = 0;
    renderSeconds.push_back(renderFrame(*renderer, view, integrator, image, frameStats, mpi.get(), &own));
    ownRenderSeconds.push_back(own);
    renderCpuSeconds.push_back(processCpuSeconds() - cpu0);
    if (a.counters == "valgrind-inside") cacheSimulationStop();
    if (counters) counters->stop();
    if (frame == 0) stats = frameStats;  // every frame does the same work; keep the first
  }
  // The statistics frame: the same work again with the costly statistics on, outside the
  // timings and the counters (every MPI rank renders it, as every rank renders every frame).
  const bool statisticsFrame = a.statistics && renderer->hasStatistics();
  if (statisticsFrame) {
    renderer->setStatistics(true);
    FrameStats frameStats;
    renderFrame(*renderer, view, integrator, image, frameStats, mpi.get(), nullptr);
    renderer->setStatistics(false);
    stats = frameStats;
  }
  nlohmann::json ranks;
  if (mpi) {
    nlohmann::json mine = rankRecord(*mpi, timingJson(ownRenderSeconds), memory, stats);
    mine["renderCpuSeconds"] = timingJson(renderCpuSeconds);
    ranks = gatherRankRecords(*mpi, mine);
    if (!mpi->root()) return 0;
  }
  if (!a.image.empty()) image.write(a.image);

  j["algorithm"] = a.algorithm;
  j["displayName"] = std::string(findAlgorithm(a.algorithm)->displayName);
  j["algorithmRevision"] = findAlgorithm(a.algorithm)->revision;
  j["view"] = viewJson(view);
  j["integrator"] = integratorName(integrator.kind());
  j["threads"] = stats.threads;  // what the renderer ran on, not what was asked
  j["threadsRequested"] = a.threads;
  j["prepareSeconds"] = prepareSeconds;
  j["renderSeconds"] = timingJson(renderSeconds);
  j["renderCpuSeconds"] = timingJson(renderCpuSeconds);
  j["heap"] = toJson(memory);
  j["heapAfterPrepareBytes"] = heapAfterPrepareBytes;
  j["memory"] = toJson(renderer->memory());
  j["imageBytes"] = image.bytes();
  j["imageNanPixels"] = image.nanPixels();
  j["frame"] = toJson(stats);
  j["statisticsFrame"] = statisticsFrame;  // frame statistics from an extra, untimed frame
  if (mpi) {
    j["rankCount"] = mpi->size();
    j["ranks"] = ranks;  // renderSeconds above: from the ranks' common start to rank 0's image
    addRankTotals(j["frame"], ranks);
  }
  if (a.counters == "perf") {
    j["counters"] = counters->report(a.repeat);
  } else {
    j["counters"] = {{"available", false}, {"reason", "not requested (--counters " + a.counters + ")"}};
  }
  j["counters_available"] = j["counters"]["available"];
  j["selfPeakRssBytes"] = selfPeakRssBytes();
  try {
    writeFileAtomic(a.out, j.dump(2) + "\n");
  } catch (...) {
    std::error_code ec;  // the image without its result is no result
    if (!a.image.empty()) std::filesystem::remove(a.image, ec);
    throw;
  }
  std::cerr << a.algorithm << ": prepare " << prepareSeconds << " s, render median " << median(renderSeconds)
            << " s, peak heap " << memory.peakBytes() << " B\n";
  return 0;
}

void addRunCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = root.add_subcommand("run", "Measure one algorithm on one scene (one JSON result)");
  addRunOptions(*app, *args);
  commands.emplace_back(app, [args]() {
    resolveDatasetName(args->scene);
    return runOne(*args);
  });
}

const CommandRegistrar kRegistrar(20, "run", addRunCommand);

}  // namespace
}  // namespace umvr
