// umvr diff A B: how far two float images are apart (max, mean and RMS absolute error, PSNR,
// pixels over thresholds), optionally as a log-scaled false-colour heatmap. The accuracy
// reports (make check-images, speed-vs-error, robustness) read its --json output.
// Exit status as idiff's: 0 the largest difference is within --warn, 1 within --fail (a
// warning), 2 beyond --fail (and 2, with a message on stderr, when the images cannot be
// compared). Both default to 0: any difference fails.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "../algorithms/common/atomic_file.h"
#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "commands.h"
#include "image_diff.h"
#include "json_report.h"

namespace umvr {

namespace {

// JSON has no infinity: an exact match has psnrDb null and identical true.
nlohmann::json diffJson(const ImageDiff& d, const std::string& a, const std::string& b) {
  nlohmann::json over = nlohmann::json::array();
  for (const auto& o : d.over) over.push_back({{"threshold", o.threshold}, {"pixels", o.pixels}});
  nlohmann::json j = {{"a", a},
                      {"b", b},
                      {"size", {d.width, d.height}},
                      {"pixels", std::uint64_t(d.width) * std::uint64_t(d.height)},
                      {"maxAbs", std::isfinite(d.maxAbs) ? nlohmann::json(d.maxAbs) : nlohmann::json(nullptr)},
                      {"maxAt", {d.maxI, d.maxJ}},
                      {"meanAbs", d.meanAbs},
                      {"rms", d.rms},
                      {"psnrDb", std::isfinite(d.psnrDb) ? nlohmann::json(d.psnrDb) : nlohmann::json(nullptr)},
                      {"identical", d.maxAbs == 0},
                      {"nanPixelsA", d.nanPixelsA},
                      {"nanPixelsB", d.nanPixelsB},
                      {"over", over}};
  return j;
}

void printDiff(const ImageDiff& d, const std::string& a, const std::string& b) {
  const double n = double(d.width) * double(d.height);
  std::printf("A: %s\nB: %s\nsize: %dx%d\n", a.c_str(), b.c_str(), d.width, d.height);
  if (d.maxAbs == 0) std::printf("max abs:  0 (identical)\n");
  else std::printf("max abs:  %.6g at pixel (%d, %d)\n", d.maxAbs, d.maxI, d.maxJ);
  std::printf("mean abs: %.6g\nrms:      %.6g\n", d.meanAbs, d.rms);
  if (std::isfinite(d.psnrDb)) std::printf("psnr:     %.2f dB\n", d.psnrDb);
  else std::printf("psnr:     inf\n");
  for (const auto& o : d.over)
    std::printf("pixels > %g: %llu of %.0f (%.4g%%)\n", o.threshold, (unsigned long long)o.pixels, n,
                100.0 * double(o.pixels) / n);
  std::printf("non-finite pixels: A %llu, B %llu\n", (unsigned long long)d.nanPixelsA,
              (unsigned long long)d.nanPixelsB);
}

Image readChecked(const std::string& path, const char* which) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(std::string(which) + ": " + path + ": no such file");
  return Image::read(path);
}

void addDiffCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    std::string a, b, heatmap;
    std::vector<double> thresholds;
    double heatmapMin = 1e-8;
    double warn = 0, fail = 0;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* app = root.add_subcommand("diff", "Compare two float images: max/mean/RMS error, PSNR, pixels over a threshold");
  app->add_option("A", args->a, "First image (.exr, .tif, .pfm; .png is read as 8-bit)")->required();
  app->add_option("B", args->b, "Second image, same size")->required();
  app->add_option("--threshold", args->thresholds,
                  "Count pixels whose largest channel difference exceeds T (repeatable; default 1e-3)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--heatmap", args->heatmap, "Write a log-scaled false-colour difference image (.png)");
  app->add_option("--heatmap-min", args->heatmapMin, "Difference shown as the darkest colour (log scale up to 1)")
      ->check(CLI::Range(1e-300, 0.5))
      ->capture_default_str();
  app->add_flag("--json", args->json, "Print the statistics as one JSON object");
  CLI::Option* failOption =
      app->add_option("--fail", args->fail, "Exit 2 when the largest channel difference exceeds T (default 0)")
          ->check(CLI::NonNegativeNumber);
  app->add_option("--warn", args->warn, "Exit 1 when it exceeds T but not --fail (default 0; at most --fail)")
      ->check(CLI::NonNegativeNumber);
  commands.emplace_back(app, [args, failOption]() {
    if (!args->heatmap.empty() && !isImageExtension(args->heatmap))
      throw InputError("--heatmap: unknown image extension in '" + args->heatmap + "' (png, exr, pfm, tif)");
    if (!args->heatmap.empty()) checkOutputPath(args->heatmap, "--heatmap");
    if (args->warn > args->fail)
      throw InputError("--warn " + std::to_string(args->warn) + " is above --fail " + std::to_string(args->fail) +
                       (failOption->count() ? "" : " (the default; give --fail too)"));
    if (args->thresholds.empty()) args->thresholds = {1e-3};
    const Image a = readChecked(args->a, "A");
    const Image b = readChecked(args->b, "B");
    const ImageDiff d = compareImages(a, b, args->thresholds, args->a, args->b);
    if (!args->heatmap.empty()) differenceHeatmap(a, b, args->heatmapMin).write(args->heatmap);
    if (args->json) std::cout << diffJson(d, args->a, args->b).dump(2) << "\n";
    else printDiff(d, args->a, args->b);
    if (!(d.maxAbs <= args->fail)) return 2;  // NaN pixels make maxAbs infinite
    return d.maxAbs > args->warn ? 1 : 0;
  });
}

const CommandRegistrar kRegistrar(40, "diff", addDiffCommand);

}  // namespace
}  // namespace umvr
