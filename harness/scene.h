// Command-line scene description shared by `umvr render`, `umvr run` and the tools: which
// mesh, view, transfer function and integrator, and how to build them.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "../algorithms/common/integrator.h"
#include "../algorithms/common/mesh.h"
#include "../algorithms/common/mesh_io.h"
#include "../algorithms/common/view.h"

namespace umvr {

struct SceneArgs {
  std::string mesh;        // path, dataset name (dataset_scene.h) or builtin:NAME (builtin:default, ...)
  std::string qFile;       // PLOT3D Q file
  std::string scalar;      // VTK array / PLOT3D scalar
  std::string split = "5"; // PLOT3D: 5 or hex
  std::string meshOrder = "input";  // input | hilbert (mesh_order.h)
  std::string size = "512x512";
  std::string dir, up, center;
  double width = 0;        // 0 = fitted
  double azimuthDeg = 0, elevationDeg = 0;  // turn dir/up as vtkCamera::Azimuth, then Elevation
  std::string tf;          // preset name or file; empty: the dataset's, else "default"
  std::string tfRange;     // "LO,HI"
  double tfUnitDistance = 1;  // ParaView preset (.json): its scalar opacity unit distance
  std::string integrator = "exact";
  bool earlyTermination = false;
};

void addMeshOptions(CLI::App& app, SceneArgs& args);
void addViewOptions(CLI::App& app, SceneArgs& args);
// Help of --option: each registered algorithm's options, defaults and accepted values.
std::string algorithmOptionHelp();

// Load or generate the mesh (throws InputError).
Mesh loadSceneMesh(const SceneArgs& args);
// Parse "X,Y,Z" (finite numbers; an underflow such as 1e-400 is read as 0 with a note);
// InputError naming `option`.
Vec3 parseVec3(const std::string& text, const std::string& option);
// Parse "WxH" (1..32768 each) into the view's image size.
void parseSize(const std::string& text, int& width, int& height);
View buildView(const SceneArgs& args, const Mesh& mesh);
Integrator buildIntegrator(const SceneArgs& args, const Mesh& mesh);
// What a result records of the scene: the view as used (and the options it came from), the
// transfer function's source and control points, and the scalar array asked for.
nlohmann::json sceneJson(const SceneArgs& args, const View& view, const Integrator& integrator);

// Built-in meshes: "default", or SHAPE-N-SPLIT with SHAPE in cube, tunnel, cavity,
// components, ushape; N cells per axis; SPLIT in hex, tet5, tet6.
Mesh makeBuiltin(const std::string& name);

}  // namespace umvr
