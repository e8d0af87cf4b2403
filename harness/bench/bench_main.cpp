// umvr-bench: Google Benchmark timings of every registered algorithm, for quick comparisons
// while developing; the paper's tables come from `umvr matrix`, one process per run.
//   Prepare/<algo>/<dataset>          view-independent preprocessing
//   Render/<algo>/<dataset>/<res>     one frame, with counters ns_per_cell_step (wall),
//                                     cpu_ns_per_cell_step (process CPU time, steadier on a
//                                     shared machine), rays_per_second and peak_heap_bytes
//   Integrator/<kind>/<thin|thick>    the shared integrator alone (integrator_bench.cpp);
//                                     UMVR_BENCH_DATASETS=builtin:tunnel-16-tet5 skips the
//                                     datasets' loading when only these are run
// Datasets: UMVR_BENCH_DATASETS (comma-separated names of datasets/data/<name>.vtk or
// builtin:NAME), default blunt and spx when built, else builtin:tunnel-16-tet5. Sizes:
// UMVR_BENCH_SIZES (default 256,512). The reference is left out unless UMVR_BENCH_REFERENCE=1.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "../../algorithms/common/error.h"
#include "../../algorithms/common/registry.h"
#include "../scene.h"
#include "../timed_frame.h"
#include "integrator_bench.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitList(const char* env, const std::string& fallback) {
  std::stringstream ss(env && *env ? env : fallback);
  std::vector<std::string> out;
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Dataset {
  std::string name;
  SceneArgs scene;
  Mesh mesh;
};

Dataset loadDataset(const std::string& name) {
  Dataset d;
  d.name = name;
  if (name.rfind("builtin:", 0) == 0) {
    d.scene.mesh = name;
    d.name = name.substr(8);
  } else {
    d.scene.mesh = "datasets/data/" + name + ".vtk";
    if (fs::exists("datasets/tf/" + name + ".tf")) d.scene.tf = "datasets/tf/" + name + ".tf";
  }
  d.scene.integrator = "psi1024";
  d.mesh = loadSceneMesh(d.scene);
  return d;
}

void prepareBench(benchmark::State& state, const std::string& algo, const Dataset* d) {
  for (auto _ : state) {
    CountingResource memory;
    auto renderer = createRenderer(algo, Options());
    renderer->prepare(d->mesh, memory);
    benchmark::DoNotOptimize(renderer.get());
    state.counters["peak_heap_bytes"] = double(memory.peakBytes());
  }
}

void renderBench(benchmark::State& state, const std::string& algo, const Dataset* d, int res) {
  SceneArgs scene = d->scene;
  scene.size = std::to_string(res) + "x" + std::to_string(res);
  const View view = buildView(scene, d->mesh);
  const Integrator integrator = buildIntegrator(scene, d->mesh);
  CountingResource memory;
  auto renderer = createRenderer(algo, Options());
  renderer->prepare(d->mesh, memory);
  Image image(view.imageWidth, view.imageHeight);
  FrameStats stats;
  double renderSeconds = 0, renderCpuSeconds = 0;  // the render alone, without the image clear
  for (auto _ : state) {
    image.clear();
    stats = FrameStats();
    const double cpu0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    renderer->render(view, integrator, image, stats);
    renderSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    renderCpuSeconds += processCpuSeconds() - cpu0;
  }
  const double frames = double(state.iterations());
  state.counters["rays_per_second"] = renderSeconds > 0 ? double(stats.rays) * frames / renderSeconds : 0;
  state.counters["ns_per_cell_step"] = stats.cellSteps ? 1e9 * renderSeconds / (frames * double(stats.cellSteps)) : 0;
  state.counters["cpu_ns_per_cell_step"] =
      stats.cellSteps ? 1e9 * renderCpuSeconds / (frames * double(stats.cellSteps)) : 0;
  state.counters["peak_heap_bytes"] = double(memory.peakBytes());
  state.counters["cell_steps"] = double(stats.cellSteps);
}

}  // namespace
}  // namespace umvr

int main(int argc, char** argv) {
  using namespace umvr;
  benchmark::Initialize(&argc, argv);
  std::string fallback;
  for (const char* n : {"blunt", "spx"})
    if (fs::exists(std::string("datasets/data/") + n + ".vtk")) fallback += std::string(fallback.empty() ? "" : ",") + n;
  if (fallback.empty()) fallback = "builtin:tunnel-16-tet5";
  static std::vector<std::unique_ptr<Dataset>> datasets;
  try {
    for (const auto& name : splitList(std::getenv("UMVR_BENCH_DATASETS"), fallback))
      datasets.push_back(std::make_unique<Dataset>(loadDataset(name)));
  } catch (const InputError& e) {
    std::cerr << "umvr-bench: " << e.what() << "\n";
    return 2;
  }
  std::vector<int> sizes;
  for (const auto& s : splitList(std::getenv("UMVR_BENCH_SIZES"), "256,512")) sizes.push_back(std::atoi(s.c_str()));
  const bool withReference = std::getenv("UMVR_BENCH_REFERENCE") && std::string(std::getenv("UMVR_BENCH_REFERENCE")) == "1";
  for (const auto& entry : algorithms()) {
    const std::string algo(entry.key);
    if (algo == "reference" && !withReference) continue;
    for (const auto& d : datasets) {
      benchmark::RegisterBenchmark(("Prepare/" + algo + "/" + d->name).c_str(),
                                   [algo, ds = d.get()](benchmark::State& s) { prepareBench(s, algo, ds); })
          ->Unit(benchmark::kMillisecond);
      for (int res : sizes)
        benchmark::RegisterBenchmark(("Render/" + algo + "/" + d->name + "/" + std::to_string(res)).c_str(),
                                     [algo, ds = d.get(), res](benchmark::State& s) { renderBench(s, algo, ds, res); })
            ->Unit(benchmark::kMillisecond);
    }
  }
  registerIntegratorBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
