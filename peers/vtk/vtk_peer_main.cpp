// umvr-vtk-peer run ...: the `umvr run` contract (same options, same result JSON) for the
// VTK peers, so that `umvr run` and `umvr matrix` dispatch to it by algorithm name. VTK
// builds its per-mesh structures inside the first Render, so that frame is reported as
// prepareSeconds (set-up plus one frame) and the following --repeat frames as renderSeconds.
#include <vtkLogger.h>
#include <vtkVersion.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "common/error.h"
#include "harness/child_process.h"
#include "harness/json_report.h"
#include "harness/run_args.h"
#include "harness/run_result.h"
#include "harness/timed_frame.h"
#include "harness/scene.h"
#include "vtk_peer.h"

namespace umvr {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int runPeer(const RunArgs& a) {
  // Validate everything cheap before the mesh is loaded, so a bad option leaves no output.
  if (std::filesystem::path(a.out).extension() != ".json")
    throw InputError("--out: expected a .json file, got '" + a.out + "'");
  if (!a.image.empty() && !isImageExtension(a.image))
    throw InputError("--image: unknown image extension in '" + a.image + "' (png, exr, pfm, tif)");
  const auto kind = parsePeer(a.algorithm);
  if (!kind) throw InputError("--algorithm: umvr-vtk-peer runs vtk-bunyk or vtk-zsweep, got '" + a.algorithm + "'");
  if (a.threads != 1) throw InputError("--threads: the VTK peers are measured on one thread, got " + std::to_string(a.threads));
  if (!a.options.empty()) throw InputError("--option: the VTK peers take no options, got '" + a.options.front() + "'");
  if (a.counters == "cachegrind" || a.counters == "valgrind-inside")
    throw InputError("--counters " + a.counters + ": not supported by the VTK peers (perf or none)");
  const IntegratorKind requested = parseIntegrator(a.scene.integrator);
  if (requested == IntegratorKind::Average || requested == IntegratorKind::Midpoint)
    throw InputError("--integrator " + a.scene.integrator +
                     ": the VTK peers integrate linear pieces with Psi (VTK's linear integrator), like exact/psi512/psi1024");

  const auto tLoad = Clock::now();
  const Mesh mesh = loadSceneMesh(a.scene);
  const double loadSeconds = secondsSince(tLoad);
  const View view = buildView(a.scene, mesh);
  const Integrator integrator = buildIntegrator(a.scene, mesh);

  VtkPeer peer(*kind, mesh, view, integrator.transferFunction());
  const auto tFirst = Clock::now();
  peer.renderFrame();
  const double prepareSeconds = secondsSince(tFirst);
  std::vector<double> renderSeconds, renderCpuSeconds, mapperSeconds;
  for (int frame = 0; frame < a.repeat; ++frame) {
    const double cpu0 = processCpuSeconds();
    const auto t0 = Clock::now();
    peer.renderFrame();
    renderSeconds.push_back(secondsSince(t0));
    renderCpuSeconds.push_back(processCpuSeconds() - cpu0);
    mapperSeconds.push_back(peer.mapperSeconds());
  }
  const Image image = peer.image();
  if (!a.image.empty()) image.write(a.image);

  nlohmann::json j = {{"status", "ok"}, {"parameters", parametersJson(a)}, {"context", buildContext()}};
  j["dataset"] = a.dataset.empty() ? mesh.label : a.dataset;
  j["mesh"] = meshJson(mesh);
  j["loadSeconds"] = loadSeconds;
  j["algorithm"] = a.algorithm;
  j["displayName"] = peerDisplayName(*kind);
  j["peer"] = {{"library", std::string("VTK ") + vtkVersion::GetVTKVersion()},
               {"summary", peerSummary(*kind)},
               {"prepareSecondsIs", "first vtkRenderWindow::Render (VTK's set-up inside the mapper plus one frame)"}};
  j["view"] = viewJson(view);
  j["integrator"] = "vtk-linear";
  j["requestedIntegrator"] = integratorName(requested);
  j["threads"] = a.threads;
  j["prepareSeconds"] = prepareSeconds;
  j["renderSeconds"] = timingJson(renderSeconds);
  j["renderCpuSeconds"] = timingJson(renderCpuSeconds);
  j["mapperSeconds"] = timingJson(mapperSeconds);
  j["heap"] = {{"available", false}, {"reason", "VTK allocates with its own new/malloc, not through our counting resource"}};
  j["imageBytes"] = image.bytes();
  j["imageNanPixels"] = image.nanPixels();
  j["counters"] = {{"available", false}, {"reason", "not collected for peers"}};
  j["counters_available"] = false;
  j["selfPeakRssBytes"] = selfPeakRssBytes();
  writeFileAtomic(a.out, j.dump(2) + "\n");
  std::cerr << a.algorithm << ": first frame " << prepareSeconds << " s, render median " << median(renderSeconds) << " s\n";
  return 0;
}

}  // namespace
}  // namespace umvr

int main(int argc, char** argv) {
  CLI::App app{"umvr-vtk-peer: VTK's unstructured-grid volume mappers under the `umvr run` contract"};
  app.require_subcommand(1, 1);
  umvr::RunArgs args;
  CLI::App* run = app.add_subcommand("run", "Measure one VTK peer on one scene (one JSON result)");
  umvr::addRunOptions(*run, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "umvr-vtk-peer: " << e.what() << "\n";
    return 2;
  }
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);
  try {
    return umvr::runPeer(args);
  } catch (const umvr::InputError& e) {
    std::cerr << "umvr-vtk-peer: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "umvr-vtk-peer: internal error: " << e.what() << "\n";
    return 3;
  }
}
