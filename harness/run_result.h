// Pieces of a `umvr run` result that every renderer's runner writes the same way: ours
// (run_command.cpp) and the VTK peers (peers/vtk), so that the tables read one format.
#pragma once
#include <nlohmann/json.hpp>

#include <vector>

#include "../algorithms/common/mesh.h"
#include "../algorithms/common/view.h"

namespace umvr {

double median(std::vector<double> v);
// {"median", "min", "all"} of per-frame seconds (v not empty).
nlohmann::json timingJson(const std::vector<double>& v);
nlohmann::json meshJson(const Mesh& mesh);
nlohmann::json viewJson(const View& view);

}  // namespace umvr
