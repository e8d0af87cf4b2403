// umvr-gen: synthetic non-convex tetrahedral meshes made with TetGen (Si 2015, "TetGen, a
// Delaunay-based quality tetrahedral mesh generator", ACM TOMS 41(2)). A shape is built as a
// PLC (plc.h), tetrahedralised with a maximum-volume constraint chosen from the shape's
// volume and the requested tet count (searched over up to eight runs until the count is
// within 5%; the promise is ±10%), optionally with a radius-edge quality
// bound (without one TetGen leaves slivers, which is what the robustness cases want), and
// given an analytic scalar. Same arguments, same bytes: TetGen is deterministic and every
// random number here comes from the seed.
//
// TetGen is AGPL: this executable is the only target that links it (ARCHITECTURE.md §1).
#include <CLI/CLI.hpp>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "../../algorithms/common/error.h"
#include "../../algorithms/common/mesh_io.h"
#include "plc.h"
#include "scalar_fields.h"
#include "tetgen_mesher.h"

namespace umvr {
namespace {

struct GenArgs {
  std::string shape = "torus";
  long long tets = 10000;
  std::string quality = "1.5";
  std::string scalar = "gaussians";
  std::uint64_t seed = 1;
  std::string out;
  double maxVolume = 0;  // given: one TetGen run with this bound, no count targeting
  double surfaceScale = 2.0;
  bool quiet = false;
};

// Keep only vertices that a tet uses (TetGen may leave input points inside removed holes).
void dropUnusedVertices(Mesh& m) {
  std::vector<std::uint32_t> remap(m.points.size(), 0xffffffffu);
  std::vector<Vec3> points;
  for (std::uint32_t& v : m.cells) {
    if (remap[v] == 0xffffffffu) {
      remap[v] = std::uint32_t(points.size());
      points.push_back(m.points[v]);
    }
    v = remap[v];
  }
  m.points = std::move(points);
  m.scalars.assign(m.points.size(), 0.0);
}

int run(const GenArgs& a) {
  if (a.tets < 100 || a.tets > 20'000'000) throw InputError("--tets: expected 100 .. 20000000, got " + std::to_string(a.tets));
  TetgenOptions options;
  if (a.quality != "none") {
    char* end = nullptr;
    options.radiusEdge = std::strtod(a.quality.c_str(), &end);
    if (a.quality.empty() || *end || !(options.radiusEdge >= 1.0) || !(options.radiusEdge <= 10.0))
      throw InputError("--quality: expected a radius-edge bound in 1.0 .. 10 or 'none', got '" + a.quality + "'");
  }
  const std::string ext = std::filesystem::path(a.out).extension().string();
  if (ext != ".vtk" && ext != ".off") throw InputError("--out: expected a .vtk or .off file name, got '" + a.out + "'");
  // Reject an unknown field before the (possibly long) meshing.
  scalarField(a.scalar, {}, a.seed);

  const double target = double(a.tets);
  // Edge length of a regular tet of the mean volume sets the resolution of curved surfaces.
  const Plc probe = makePlc(a.shape, 1.0);
  const double meanVolume = probe.volume / target;
  const double edge = std::cbrt(6 * std::sqrt(2.0) * meanVolume);

  const auto t0 = std::chrono::steady_clock::now();
  // The count falls steeply with the volume bound and, with a quality bound on small meshes,
  // jumps on small meshes (a bound just below the size of the first tets splits them all,
  // and quality refinement cascades), and the surface sets a floor. So search: multiplicative
  // steps until the target is bracketed, then log-log interpolation inside the bracket; when
  // that misses, try the next surface resolution (the jumps move with it). Stop within 5%
  // inside one resolution, or within 10% after one; keep the closest mesh. Deterministic.
  Mesh m;
  double best = INFINITY;
  int runs = 0;
  const std::vector<double> surfaceScales =
      a.maxVolume > 0 ? std::vector<double>{a.surfaceScale}
                      : std::vector<double>{a.surfaceScale,        a.surfaceScale * 1.25, a.surfaceScale * 0.8,
                                            a.surfaceScale * 1.5,  a.surfaceScale * 0.65, a.surfaceScale * 1.8};
  for (const double scale : surfaceScales) {
    const Plc plc = makePlc(a.shape, scale * edge);
    options.maxVolume = a.maxVolume > 0 ? a.maxVolume : 1.6 * meanVolume;
    double vLo = 0, nLo = 0, vHi = 0, nHi = 0;  // bounds that gave too many / too few tets
    for (int inner = 0; inner < (a.maxVolume > 0 ? 1 : 5); ++inner) {
      Mesh trial = tetrahedralize(plc, options);
      ++runs;
      const double n = double(trial.cellCount()), ratio = n / target;
      if (!a.quiet)
        std::fprintf(stderr, "umvr-gen: run %d: surface %.3g, max volume %.6g -> %.0f tets (%.1f%% of target)\n",
                     runs, scale * edge, options.maxVolume, n, 100 * ratio);
      if (std::fabs(std::log(ratio)) < best) best = std::fabs(std::log(ratio)), m = std::move(trial);
      if (std::fabs(ratio - 1) <= 0.05) break;
      if (ratio > 1 && (vLo == 0 || options.maxVolume > vLo)) vLo = options.maxVolume, nLo = n;
      if (ratio < 1 && (vHi == 0 || options.maxVolume < vHi)) vHi = options.maxVolume, nHi = n;
      if (vLo > 0 && vHi > 0) {
        if (vHi / vLo < 1.03) break;  // a jump: no bound in between gives the target
        const double slope = std::log(nHi / nLo) / std::log(vHi / vLo);
        double v = slope < 0 ? std::exp(std::log(vLo) + std::log(target / nLo) / slope) : std::sqrt(vLo * vHi);
        if (!(v > vLo * 1.01 && v < vHi / 1.01)) v = std::sqrt(vLo * vHi);
        options.maxVolume = v;
      } else {
        options.maxVolume *= std::clamp(ratio, 0.25, 4.0);
      }
    }
    if (std::exp(best) <= 1.10) break;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double ratio = double(m.cellCount()) / target;
  if (a.maxVolume == 0 && std::fabs(ratio - 1) > 0.10)
    throw InputError("--tets " + std::to_string(a.tets) + ": the closest TetGen mesh of shape " + a.shape + " has " +
                     std::to_string(m.cellCount()) + " tets (outside ±10%; below a shape's floor its surface alone needs more tets)");
  dropUnusedVertices(m);
  m.scalars = scalarField(a.scalar, m.points, a.seed);
  finalizeMesh(m, "umvr-gen " + a.shape);
  m.label = "umvr-gen " + a.shape + " tets=" + std::to_string(a.tets) + " quality=" + a.quality + " scalar=" +
            a.scalar + " seed=" + std::to_string(a.seed);
  if (ext == ".vtk") writeVtk(m, a.out, true, a.scalar);
  else writeOff(m, a.out);
  if (!a.quiet)
    std::fprintf(stderr, "umvr-gen: %s: %zu vertices, %zu tets (%d TetGen runs, %.2f s)\n", a.out.c_str(),
                 m.points.size(), m.cellCount(), runs, seconds);
  return 0;
}

}  // namespace
}  // namespace umvr

int main(int argc, char** argv) {
  umvr::GenArgs a;
  CLI::App app{"umvr-gen: synthetic tetrahedral meshes made with TetGen"};
  std::string shapes;
  for (const auto& s : umvr::plcShapeNames()) shapes += (shapes.empty() ? "" : ", ") + s;
  app.add_option("--shape", a.shape, "Shape: " + shapes)->capture_default_str();
  app.add_option("--tets", a.tets, "Number of tets to aim for (reached within ±10%)")->capture_default_str();
  app.add_option("--quality", a.quality, "Radius-edge bound (TetGen -q), or none (slivers stay)")->capture_default_str();
  app.add_option("--scalar", a.scalar, "Scalar field: distance, gaussians, noise")->capture_default_str();
  app.add_option("--seed", a.seed, "Seed of the scalar field")->capture_default_str();
  app.add_option("--out", a.out, "Output mesh (.vtk binary or .off)")->required();
  app.add_option("--max-volume", a.maxVolume, "Fixed TetGen volume bound (one run; --tets then only sets the surface resolution)");
  app.add_option("--surface-scale", a.surfaceScale, "Surface edge length over the mean tet edge")->capture_default_str();
  app.add_flag("--quiet", a.quiet, "Print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return umvr::run(a);
  } catch (const umvr::InputError& e) {
    std::cerr << "umvr-gen: " << e.what() << "\n";
    return 2;
  }
}
