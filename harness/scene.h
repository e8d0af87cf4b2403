// Command-line scene description shared by `umvr render`, `umvr run` and the tools: which
// mesh, view, transfer function and integrator, and how to build them.
#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "../algorithms/common/integrator.h"
#include "../algorithms/common/mesh.h"
#include "../algorithms/common/mesh_io.h"
#include "../algorithms/common/view.h"

namespace umvr {

struct SceneArgs {
  std::string mesh;        // path, or builtin:NAME (builtin:default, builtin:tunnel-16-tet5, ...)
  std::string qFile;       // PLOT3D Q file
  std::string scalar;      // VTK array / PLOT3D scalar
  std::string split = "5"; // PLOT3D: 5 or hex
  std::string size = "512x512";
  std::string dir, up, center;
  double width = 0;        // 0 = fitted
  std::string tf = "default";  // preset name or file
  std::string tfRange;     // "LO,HI"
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

// Built-in meshes: "default", or SHAPE-N-SPLIT with SHAPE in cube, tunnel, cavity,
// components, ushape; N cells per axis; SPLIT in hex, tet5, tet6.
Mesh makeBuiltin(const std::string& name);

}  // namespace umvr
