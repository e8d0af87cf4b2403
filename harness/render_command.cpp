// umvr render: the contract every script and test uses (one frame of one algorithm).
#include <filesystem>
#include <iostream>
#include <optional>

#include "../algorithms/common/atomic_file.h"
#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "../algorithms/common/registry.h"
#include "commands.h"
#include "dataset_scene.h"
#include "json_report.h"
#include "mpi_session.h"
#include "rank_report.h"
#include "scene.h"
#include "timed_frame.h"

namespace umvr {

namespace {

void addRenderCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    SceneArgs scene;
    std::string algorithm, out, stats, background;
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
  app->add_option("--stats", args->stats,
                  "Write timings, memory and frame statistics as JSON (the frame then collects the costly "
                  "statistics too, e.g. VF-Ray's face-creation histogram: for timings use `umvr run`)");
  app->add_option("--background", args->background,
                  "Composite over the opaque colour R,G,B (each 0..1) before writing: an opaque image");
  commands.emplace_back(app, [args]() {
    // Validate everything cheap before any heavy work, so a bad option leaves no output.
    if (!isImageExtension(args->out))
      throw InputError("--out: unknown image extension in '" + args->out + "' (png, exr, pfm, tif)");
    if (!args->stats.empty() && std::filesystem::path(args->stats).extension() != ".json")
      throw InputError("--stats: expected a .json file, got '" + args->stats + "'");
    checkOutputPath(args->out, "--out");
    if (!args->stats.empty()) checkOutputPath(args->stats, "--stats");
    std::optional<Vec3> background;
    if (!args->background.empty()) {
      background = parseVec3(args->background, "--background");
      for (double c : {background->x, background->y, background->z})
        if (c < 0 || c > 1) throw InputError("--background: each of R,G,B must lie in 0..1, got '" + args->background + "'");
    }
    // Under mpirun: this rank renders its share, rank 0 writes everything.
    const std::unique_ptr<MpiSession> mpi = MpiSession::fromEnvironment();
    CountingResource memory;  // declared first: it must outlive the renderer's containers
    auto renderer = createRenderer(args->algorithm, Options::parse(args->options));
    renderer->setThreads(args->threads);
    if (mpi) renderer->setShare(mpi->share());
    // One frame, not a measurement: with --stats it collects everything there is to report.
    renderer->setStatistics(!args->stats.empty());
    resolveDatasetName(args->scene);
    const Mesh mesh = loadSceneMesh(args->scene);
    if (mesh.cellType == CellType::Hex && !renderer->capabilities().hexes)
      throw InputError("--algorithm " + args->algorithm + ": does not render hexahedral meshes");
    const View view = buildView(args->scene, mesh);
    const Integrator integrator = buildIntegrator(args->scene, mesh);

    TimedFrame frame = prepareAndRender(*renderer, mesh, memory, view, integrator, mpi.get());
    nlohmann::json ranks;
    if (mpi) {
      ranks = gatherRankRecords(*mpi, rankRecord(*mpi, frame.ownRenderSeconds, memory, frame.stats));
      if (!mpi->root()) return 0;
      frame.stats.nanPixels = frame.image.nanPixels();
    }
    if (background) frame.image.compositeOver(background->x, background->y, background->z);
    frame.image.write(args->out);
    // The image and its statistics are one result: when the statistics cannot be written,
    // the image goes too.
    if (!args->stats.empty()) try {
      nlohmann::json j = {{"algorithm", args->algorithm},
                          {"mesh", mesh.label},
                          {"cellNote", mesh.cellNote},
                          {"scalarNote", mesh.scalarNote},
                          {"size", {view.imageWidth, view.imageHeight}},
                          {"scene", sceneJson(args->scene, view, integrator)},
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
      if (mpi) {
        j["rankCount"] = mpi->size();
        j["ranks"] = ranks;
        addRankTotals(j["frame"], ranks);
      }
      writeFileAtomic(args->stats, j.dump(2) + "\n");
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(args->out, ec);
      throw;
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
