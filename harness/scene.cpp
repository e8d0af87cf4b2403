#include "scene.h"

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "../algorithms/common/diagnostics.h"
#include "../algorithms/common/error.h"
#include "../algorithms/common/image.h"
#include "../algorithms/common/mesh_order.h"
#include "../algorithms/common/orbit.h"
#include "../algorithms/common/paraview_tf.h"
#include "../algorithms/common/registry.h"
#include "../algorithms/common/synthetic.h"

namespace umvr {
Vec3 parseVec3(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(item.c_str(), &end);
    // ERANGE with a result below 1 is an underflow (1e-400): strtod's 0 or denormal is kept.
    const bool underflow = errno == ERANGE && std::fabs(x) < 1;
    if (item.empty() || *end || (errno && !underflow) || !std::isfinite(x))
      throw InputError(option + ": expected X,Y,Z with finite numbers, got '" + text + "'");
    if (underflow)
      note(option + ": " + item + " is below the smallest double and was read as " + (x == 0 ? "0" : "a denormal"));
    v.push_back(x);
  }
  if (v.size() != 3) throw InputError(option + ": expected X,Y,Z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

namespace {

// A direction only matters up to its length: scale it so its largest component is 1, which
// keeps 1e200,1e200,0 and 1e-200,0,0 from overflowing or underflowing when normalised.
Vec3 direction(const Vec3& v) {
  const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return m > 0 && std::isfinite(m) ? v * (1.0 / m) : v;
}

}  // namespace

void addMeshOptions(CLI::App& app, SceneArgs& a) {
  app.add_option("--mesh", a.mesh,
                 "Mesh file (.off, .vtk, .vtu, .node/.ele, PLOT3D xyz with --q), a dataset of datasets/manifest.json "
                 "(blunt, post, spx, ...: built on demand, with its transfer function and view), or builtin:NAME")
      ->required();
  app.add_option("--q", a.qFile, "PLOT3D solution (Q) file; makes --mesh a PLOT3D XYZ grid");
  app.add_option("--scalar", a.scalar, "VTK point or cell array (.vtu: vectors give their magnitude, cell data a volume-weighted vertex average), or PLOT3D density|velocity|q0..q4");
  app.add_option("--split", a.split, "PLOT3D cells: 5 (5 tets per hex, default) or hex");
  app.add_option("--mesh-order", a.meshOrder,
                 "input (as loaded) or hilbert (vertices and cells renumbered along a Hilbert curve, for every "
                 "algorithm alike; a hex mesh keeps its vertex ids)")
      ->capture_default_str();
}

std::string algorithmOptionHelp() {
  std::string help = "Algorithm option KEY=VALUE (repeatable); each algorithm's:";
  for (const AlgorithmEntry& entry : algorithms()) help += "\n  " + std::string(entry.key) + ": " + optionSummary(entry);
  return help;
}

void addViewOptions(CLI::App& app, SceneArgs& a) {
  app.add_option("--size", a.size, "Image size WxH")->capture_default_str();
  app.add_option("--dir", a.dir, "View direction X,Y,Z (rays travel along it; default 0,0,-1)");
  app.add_option("--up", a.up, "Up vector X,Y,Z (default 0,1,0, or 0,0,1 when looking along y)");
  app.add_option("--center", a.center, "View centre X,Y,Z (default: bounding box centre)");
  app.add_option("--width", a.width, "World units across the image (default: fitted with a 5% margin)");
  app.add_option("--azimuth", a.azimuthDeg,
                 "Degrees to turn the view about --up around the centre, as vtkCamera::Azimuth (default 0)");
  app.add_option("--elevation", a.elevationDeg,
                 "Degrees to turn the view about its right axis after --azimuth, as vtkCamera::Elevation (default 0)");
  app.add_option("--tf", a.tf, "Transfer function: a file (s r g b tau per line), a ParaView preset .json, or a preset: "
                 "default, gray, spike (default: the dataset's, else 'default')");
  app.add_option("--tf-unit-distance", a.tfUnitDistance,
                 "ParaView .json only: its Scalar Opacity Unit Distance, in world units (tau = -ln(1-opacity)/D)")
      ->capture_default_str();
  app.add_option("--tf-range", a.tfRange, "Rescale the transfer function onto LO,HI");
  app.add_option("--integrator", a.integrator, "exact|psi512|psi1024|average|midpoint")->capture_default_str();
  app.add_flag("--early-termination", a.earlyTermination, "Stop rays at alpha >= 0.999");
}

Mesh makeBuiltin(const std::string& name) {
  if (name == "default") return makeDefaultScene();
  // SHAPE-N-SPLIT
  const auto d1 = name.find('-'), d2 = name.rfind('-');
  if (d1 != std::string::npos && d2 != d1) {
    const std::string shape = name.substr(0, d1), nText = name.substr(d1 + 1, d2 - d1 - 1), sp = name.substr(d2 + 1);
    char* end = nullptr;
    const long n = std::strtol(nText.c_str(), &end, 10);
    GridSplit split;
    bool ok = !nText.empty() && !*end && n >= 2 && n <= 256;
    if (sp == "hex") split = GridSplit::Hex;
    else if (sp == "tet5") split = GridSplit::Tet5;
    else if (sp == "tet6") split = GridSplit::Tet6;
    else ok = false;
    if (ok) return makeShape(shape, int(n), split);
  }
  throw InputError("--mesh builtin:" + name +
                   ": unknown built-in mesh (default, or SHAPE-N-SPLIT such as tunnel-16-tet5: shapes cube, "
                   "tunnel, cavity, components, ushape; N in 2..256; split hex, tet5, tet6)");
}

namespace {

Mesh loadAsGiven(const SceneArgs& a) {
  if (a.mesh.rfind("builtin:", 0) == 0) {
    if (!a.qFile.empty()) throw InputError("--q: not used with a built-in mesh");
    return makeBuiltin(a.mesh.substr(8));
  }
  LoadOptions o;
  o.scalar = a.scalar;
  o.qFile = a.qFile;
  if (a.split == "5") o.split = PlotSplit::Tet5;
  else if (a.split == "hex") o.split = PlotSplit::Hex;
  else throw InputError("--split: expected 5 or hex, got '" + a.split + "'");
  return loadMesh(a.mesh, o);
}

}  // namespace

Mesh loadSceneMesh(const SceneArgs& a) {
  const MeshOrder order = parseMeshOrder(a.meshOrder);  // before the load: a typo costs nothing
  Mesh mesh = loadAsGiven(a);
  applyMeshOrder(mesh, order);
  return mesh;
}

void parseSize(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  auto num = [&](const std::string& s) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || errno || v < 1 || v > 32768)
      throw InputError("--size: expected WxH with 1 <= W, H <= 32768, got '" + text + "'");
    return int(v);
  };
  if (x == std::string::npos) throw InputError("--size: expected WxH, got '" + text + "'");
  w = num(text.substr(0, x));
  h = num(text.substr(x + 1));
  if (std::uint64_t(w) * std::uint64_t(h) > Image::kMaxImagePixels)
    throw InputError("--size: " + text + " is more than 2^28 pixels (16384x16384)");
}

View buildView(const SceneArgs& a, const Mesh& mesh) {
  int w, h;
  parseSize(a.size, w, h);
  Vec3 dir = a.dir.empty() ? Vec3{0, 0, -1} : direction(parseVec3(a.dir, "--dir"));
  Vec3 up{0, 1, 0};
  if (!a.up.empty()) up = direction(parseVec3(a.up, "--up"));
  else if (length(dir) > 0 && length(cross(normalize(dir), up)) < 1e-6) up = {0, 0, 1};
  if (!std::isfinite(a.azimuthDeg) || !std::isfinite(a.elevationDeg))
    throw InputError("--azimuth/--elevation: must be finite numbers of degrees");
  orbit(dir, up, a.azimuthDeg, a.elevationDeg);
  View v = fitView(mesh, dir, up, w, h);
  if (!a.center.empty()) v.center = parseVec3(a.center, "--center");
  if (a.width != 0) v.width = a.width;
  // A fitted view overflows when the mesh's extent does not fit in a double: say so, rather
  // than blame a --width or --center the user did not give.
  if ((a.width == 0 && !std::isfinite(v.width)) || (a.center.empty() && !isFinite(v.center))) {
    const Bounds b = mesh.bounds();
    std::ostringstream s;
    s.precision(3);
    s << "--mesh " << mesh.label << ": its bounds (" << b.lo.x << "," << b.lo.y << "," << b.lo.z << ") to (" << b.hi.x
      << "," << b.hi.y << "," << b.hi.z << ") are too large to fit a view in double precision"
      << " (give --center and --width, or rescale the mesh)";
    throw InputError(s.str());
  }
  validateView(v);
  return v;
}

Integrator buildIntegrator(const SceneArgs& a, const Mesh& mesh) {
  const IntegratorKind kind = parseIntegrator(a.integrator);
  const auto [sLo, sHi] = mesh.scalarRange();
  TransferFunction tf;
  bool isPreset = false;
  const std::string name = a.tf.empty() ? "default" : a.tf;
  for (const auto& p : TransferFunction::presetNames()) isPreset |= p == name;
  if (isPreset) tf = TransferFunction::preset(name, sLo, sHi, mesh.bounds().diagonal());
  else if (std::filesystem::path(name).extension() == ".json") tf = loadParaViewPreset(name, a.tfUnitDistance);
  else tf = TransferFunction::load(name);
  if (!a.tfRange.empty()) {
    const auto comma = a.tfRange.find(',');
    char *e1 = nullptr, *e2 = nullptr;
    const std::string l = a.tfRange.substr(0, comma), r = comma == std::string::npos ? "" : a.tfRange.substr(comma + 1);
    const double lo = std::strtod(l.c_str(), &e1), hi = std::strtod(r.c_str(), &e2);
    if (comma == std::string::npos || l.empty() || r.empty() || *e1 || *e2 || !(hi > lo) || !std::isfinite(lo) ||
        !std::isfinite(hi))
      throw InputError("--tf-range: expected LO,HI with LO < HI, got '" + a.tfRange + "'");
    tf = tf.rescaled(lo, hi);
  }
  return Integrator(kind, std::move(tf), a.earlyTermination);
}

nlohmann::json sceneJson(const SceneArgs& a, const View& v, const Integrator& integrator) {
  auto vec = [](const Vec3& x) { return nlohmann::json::array({x.x, x.y, x.z}); };
  nlohmann::json points = nlohmann::json::array();
  for (const TfPoint& p : integrator.transferFunction().points()) points.push_back({p.s, p.r, p.g, p.b, p.tau});
  return {{"view",
           {{"dir", vec(v.dir)},
            {"up", vec(v.up)},
            {"center", vec(v.center)},
            {"width", v.width},
            {"imageSize", {v.imageWidth, v.imageHeight}},
            {"projection", "orthographic"},
            {"azimuthDeg", a.azimuthDeg},
            {"elevationDeg", a.elevationDeg}}},
          {"transferFunction",
           {{"source", a.tf.empty() ? "default" : a.tf},
            {"range", a.tfRange},
            {"unitDistance", a.tfUnitDistance},
            {"points", points}}},
          {"scalar", a.scalar.empty() ? "the file's default" : a.scalar}};
}

}  // namespace umvr
