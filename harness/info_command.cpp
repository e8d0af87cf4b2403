// umvr info: the paper's Table 1 row of a mesh.
#include <iostream>
#include <optional>

#include "../algorithms/common/error.h"
#include "../algorithms/common/mesh_info.h"
#include "../datasets/validate.h"
#include "commands.h"
#include "dataset_scene.h"
#include "json_report.h"
#include "scene.h"

namespace umvr {

namespace {

void addInfoCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    SceneArgs scene;
    bool json = false;
    bool validate = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* app = root.add_subcommand("info", "Counts of a mesh: vertices, cells, faces, boundary faces");
  app->add_option("mesh", args->scene.mesh, "Mesh file, dataset name (blunt, spx, ...) or builtin:NAME");
  addMeshOptions(*app, args->scene);
  app->get_option("--mesh")->required(false);
  app->add_flag("--json", args->json, "Print JSON");
  app->add_flag("--validate", args->validate,
                "Check the mesh with exact predicates (orientation, folded and non-manifold faces, closed "
                "boundary); exit 1 when invalid");
  commands.emplace_back(app, [args]() {
    if (args->scene.mesh.empty()) throw InputError("info: give a mesh (umvr info MESH)");
    resolveDatasetName(args->scene);  // `umvr info blunt`, as render and run take it
    const Mesh mesh = loadSceneMesh(args->scene);
    const MeshInfo i = computeMeshInfo(mesh);
    std::optional<ValidationReport> check;
    if (args->validate) check = validateMesh(mesh);
    const int status = check && !check->valid() ? 1 : 0;
    if (args->json) {
      nlohmann::json j = toJson(i);
      j["mesh"] = mesh.label;
      j["cellNote"] = mesh.cellNote;
      j["scalarNote"] = mesh.scalarNote;
      if (check) j["validation"] = toJson(*check);
      std::cout << j.dump(2) << "\n";
      return status;
    }
    std::cout << "mesh             " << mesh.label << "\n"
              << "vertices         " << i.vertices << "\n"
              << "tets             " << i.tets << "\n"
              << "hexes            " << i.hexes << "\n"
              << "faces            " << i.faces << "\n"
              << "boundary faces   " << i.boundaryFaces << "\n"
              << "non-manifold     " << i.nonManifoldFaces << "\n"
              << "zero-volume      " << i.zeroVolumeCells << "\n"
              << "bounds           " << i.bounds.lo.x << " " << i.bounds.lo.y << " " << i.bounds.lo.z << " .. "
              << i.bounds.hi.x << " " << i.bounds.hi.y << " " << i.bounds.hi.z << "\n"
              << "scalar range     " << i.scalarMin << " .. " << i.scalarMax << "\n"
              << "bytes            " << i.meshBytes << "\n";
    if (!mesh.cellNote.empty()) std::cout << "cells            " << mesh.cellNote << "\n";
    if (!mesh.scalarNote.empty()) std::cout << "scalar           " << mesh.scalarNote << "\n";
    if (check) std::cout << "validation       " << check->text();
    return status;
  });
}

const CommandRegistrar kRegistrar(20, "info", addInfoCommand);

}  // namespace
}  // namespace umvr
