#include "run_result.h"

#include <algorithm>

namespace umvr {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json timingJson(const std::vector<double>& v) {
  return {{"median", median(v)}, {"min", *std::min_element(v.begin(), v.end())}, {"all", v}};
}

nlohmann::json meshJson(const Mesh& mesh) {
  return {{"label", mesh.label},
          {"vertices", mesh.points.size()},
          {"cells", mesh.cellCount()},
          {"cellType", mesh.cellType == CellType::Tet ? "tet" : "hex"},
          {"zeroVolumeCells", mesh.zeroVolumeCells},
          {"cellNote", mesh.cellNote},
          {"scalarNote", mesh.scalarNote},
          {"meshBytes", mesh.bytes()}};
}

nlohmann::json viewJson(const View& view) {
  return {{"dir", {view.dir.x, view.dir.y, view.dir.z}},
          {"up", {view.up.x, view.up.y, view.up.z}},
          {"center", {view.center.x, view.center.y, view.center.z}},
          {"width", view.width},
          {"imageWidth", view.imageWidth},
          {"imageHeight", view.imageHeight}};
}

}  // namespace umvr
