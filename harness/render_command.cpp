// umvr render: the contract every script and test uses (one frame of one algorithm).
#include <filesystem>
#include <iostream>

#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "../algorithms/common/registry.h"
#include "commands.h"
#include "json_report.h"
#include "scene.h"
#include "timed_frame.h"

namespace umvr {

namespace {

void addRenderCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    SceneArgs scene;
    std::string algorithm, out, stats;
    std::vector<std::string> options;
    int threads = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* app = root.add_subcommand("render", "Render one frame with one algorithm");
  app->add_option("--algorithm", args->algorithm, "Algorithm: " + algorithmList())->required();
  addMeshOptions(*app, args->scene);
  addViewOptions(*app, args->scene);
  app->add_option("--option", args->options, algorithmOptionHelp());
  app->add_option("--threads", args->threads, "Render threads")->check(CLI::Range(1, 256))->capture_default_str();
  app->add_option("--out", args->out, "Output image (.png 8-bit straight alpha; .exr/.pfm/.tif float premultiplied)")
      ->required();
  app->add_option("--stats", args->stats, "Write timings, memory and frame statistics as JSON");
  commands.emplace_back(app, [args]() {
    // Validate everything cheap before any heavy work, so a bad option leaves no output.
    if (!isImageExtension(args->out))
      throw InputError("--out: unknown image extension in '" + args->out + "' (png, exr, pfm, tif)");
    if (!args->stats.empty() && std::filesystem::path(args->stats).extension() != ".json")
      throw InputError("--stats: expected a .json file, got '" + args->stats + "'");
    CountingResource memory;  // declared first: it must outlive the renderer's containers
    auto renderer = createRenderer(args->algorithm, Options::parse(args->options));
    renderer->setThreads(args->threads);
    const Mesh mesh = loadSceneMesh(args->scene);
    if (mesh.cellType == CellType::Hex && !renderer->capabilities().hexes)
      throw InputError("--algorithm " + args->algorithm + ": does not render hexahedral meshes");
    const View view = buildView(args->scene, mesh);
    const Integrator integrator = buildIntegrator(args->scene, mesh);

    const TimedFrame frame = prepareAndRender(*renderer, mesh, memory, view, integrator);
    frame.image.write(args->out);
    if (!args->stats.empty()) {
      nlohmann::json j = {{"algorithm", args->algorithm},
                          {"mesh", mesh.label},
                          {"size", {view.imageWidth, view.imageHeight}},
                          {"integrator", integratorName(integrator.kind())},
                          {"threads", frame.stats.threads},
                          {"threadsRequested", args->threads},
                          {"prepareSeconds", frame.prepareSeconds},
                          {"renderSeconds", frame.renderSeconds},
                          {"memory", toJson(renderer->memory())},
                          {"heap", toJson(memory)},
                          {"imageBytes", frame.image.bytes()},
                          {"frame", toJson(frame.stats)},
                          {"context", buildContext()}};
      writeFileAtomic(args->stats, j.dump(2) + "\n");
    }
    std::cerr << args->algorithm << ": prepare " << frame.prepareSeconds << " s, render "
              << frame.renderSeconds << " s, peak heap " << memory.peakBytes() << " B, unresolved "
              << frame.stats.unresolvedPixels << "\n";
    return 0;
  });
}

const CommandRegistrar kRegistrar(10, "render", addRenderCommand);

}  // namespace
}  // namespace umvr
