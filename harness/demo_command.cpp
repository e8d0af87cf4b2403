// umvr demo: the main job on the built-in default scene (`make run`): render it with every
// registered algorithm, write the images, and print one line per algorithm with its time,
// peak heap and largest difference to the reference.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "../algorithms/common/error.h"
#include "../algorithms/common/registry.h"
#include "commands.h"
#include "json_report.h"
#include "scene.h"
#include "timed_frame.h"

namespace umvr {
namespace {

void addDemoCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    SceneArgs scene;
    std::string outDir = "results/run";
    int threads = 1;
  };
  auto args = std::make_shared<Args>();
  args->scene.mesh = "builtin:default";
  args->scene.size = "256x256";
  args->scene.dir = "-0.35,-0.45,-1";
  CLI::App* app = root.add_subcommand("demo", "Render the built-in default scene with every algorithm (make run)");
  app->add_option("--out-dir", args->outDir, "Folder for the images and summary.json")->capture_default_str();
  app->add_option("--mesh", args->scene.mesh, "Mesh (default: the built-in scene)")->capture_default_str();
  addViewOptions(*app, args->scene);
  app->add_option("--threads", args->threads, "Render threads")->check(CLI::Range(1, 256))->capture_default_str();
  commands.emplace_back(app, [args]() {
    const Mesh mesh = loadSceneMesh(args->scene);
    const View view = buildView(args->scene, mesh);
    const Integrator integrator = buildIntegrator(args->scene, mesh);
    std::error_code ec;
    std::filesystem::create_directories(args->outDir, ec);
    if (ec) throw InputError("--out-dir " + args->outDir + ": " + ec.message());

    std::printf("scene: %s, %zu cells, %dx%d, integrator %s, %d thread(s)\n", mesh.label.c_str(), mesh.cellCount(),
                view.imageWidth, view.imageHeight, integratorName(integrator.kind()), args->threads);
    std::printf("%-10s %12s %12s %14s %12s %s\n", "algorithm", "prepare s", "render s", "peak heap MB", "max diff",
                "unresolved");
    Image referenceImage;
    nlohmann::json summary = {{"mesh", mesh.label}, {"size", {view.imageWidth, view.imageHeight}},
                              {"integrator", integratorName(integrator.kind())}, {"context", buildContext()}};
    // The reference is first in the table: the others are compared with it.
    for (const AlgorithmEntry& entry : algorithms()) {
      CountingResource memory;
      auto renderer = createRenderer(entry.key, Options{});
      renderer->setThreads(args->threads);
      if (mesh.cellType == CellType::Hex && !renderer->capabilities().hexes) continue;
      const TimedFrame frame = prepareAndRender(*renderer, mesh, memory, view, integrator);
      const std::string base = args->outDir + "/" + std::string(entry.key);
      frame.image.write(base + ".png");
      frame.image.write(base + ".exr");
      if (entry.key == "reference") referenceImage = frame.image;
      const double diff = maxAbsDifference(frame.image, referenceImage);
      std::printf("%-10s %12.4f %12.4f %14.3f %12.3g %llu\n", std::string(entry.key).c_str(), frame.prepareSeconds,
                  frame.renderSeconds, memory.peakBytes() / 1e6, diff, (unsigned long long)frame.stats.unresolvedPixels);
      std::fflush(stdout);
      summary["algorithms"][std::string(entry.key)] = {{"prepareSeconds", frame.prepareSeconds},
                                                        {"renderSeconds", frame.renderSeconds},
                                                        {"peakHeapBytes", memory.peakBytes()},
                                                        {"maxAbsDiffToReference", diff},
                                                        {"frame", toJson(frame.stats)}};
    }
    writeFileAtomic(args->outDir + "/summary.json", summary.dump(2) + "\n");
    std::printf("images and summary.json in %s/\n", args->outDir.c_str());
    return 0;
  });
}

const CommandRegistrar kRegistrar(5, "demo", addDemoCommand);

}  // namespace
}  // namespace umvr
