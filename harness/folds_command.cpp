// umvr folds: where a mesh folds (interior faces with both cells on one side: `umvr info
// --validate`) and which pixels of a view lie over those cells. With --diff A B it says how
// many of the pixels where A and B differ lie there: if all do, the disagreement is the
// mesh's (overlapping cells have no single line integral), not a renderer's.
#include <cstdio>
#include <iostream>

#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "../datasets/validate.h"
#include "commands.h"
#include "footprint.h"
#include "image_diff.h"
#include "scene.h"

namespace umvr {
namespace {

void addFoldsCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    SceneArgs scene;
    std::vector<std::string> diff;
    std::vector<double> thresholds;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* app = root.add_subcommand("folds", "Folded faces of a mesh and the pixels over them (optionally: "
                                               "how many pixels where two images differ lie there)");
  addMeshOptions(*app, args->scene);
  addViewOptions(*app, args->scene);
  app->add_option("--diff", args->diff, "Two images of this view (A B) to compare")->expected(2);
  app->add_option("--threshold", args->thresholds, "Difference thresholds (repeatable; default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--json", args->json, "Print one JSON object");
  commands.emplace_back(app, [args]() {
    if (args->thresholds.empty()) args->thresholds = {1e-6};
    const Mesh mesh = loadSceneMesh(args->scene);
    const View view = buildView(args->scene, mesh);
    // Read and check the images before the (slow, exact) validation of the mesh.
    Image a, b;
    if (!args->diff.empty()) {
      a = Image::read(args->diff[0]);
      b = Image::read(args->diff[1]);
      requireSameSize(a, b, args->diff[0], args->diff[1]);
      if (a.width() != view.imageWidth || a.height() != view.imageHeight)
        throw InputError("--diff: the images are " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                         ", the view (--size) is " + std::to_string(view.imageWidth) + "x" +
                         std::to_string(view.imageHeight));
    }
    const ValidationReport report = validateMesh(mesh);
    const std::vector<std::uint8_t> mask = cellFootprint(mesh, view, report.foldedFaceCells);
    std::uint64_t footprintPixels = 0;
    for (const std::uint8_t m : mask) footprintPixels += m;
    nlohmann::json j = {{"mesh", mesh.label},
                        {"size", {view.imageWidth, view.imageHeight}},
                        {"foldedFaces", report.foldedFaces},
                        {"foldedFaceCells", report.foldedFaceCells.size()},
                        {"footprintPixels", footprintPixels}};
    if (!args->diff.empty()) {
      const ImageDiff d = compareImages(a, b, args->thresholds, args->diff[0], args->diff[1], &mask);
      nlohmann::json over = nlohmann::json::array();
      for (const ThresholdCount& o : d.over)
        over.push_back({{"threshold", o.threshold}, {"pixels", o.pixels}, {"underFolds", o.pixelsInMask}});
      j["diff"] = {{"a", args->diff[0]}, {"b", args->diff[1]}, {"over", over}};
    }
    if (args->json) {
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("mesh: %s\nfolded faces: %llu (%zu cells)\npixels over those cells at %dx%d: %llu\n",
                mesh.label.c_str(), (unsigned long long)report.foldedFaces, report.foldedFaceCells.size(),
                view.imageWidth, view.imageHeight, (unsigned long long)footprintPixels);
    if (j.contains("diff"))
      for (const auto& o : j["diff"]["over"])
        std::printf("pixels differing by > %g: %llu, of them over folded cells: %llu\n", o["threshold"].get<double>(),
                    o["pixels"].get<unsigned long long>(), o["underFolds"].get<unsigned long long>());
    return 0;
  });
}

const CommandRegistrar kRegistrar(45, "folds", addFoldsCommand);

}  // namespace
}  // namespace umvr
