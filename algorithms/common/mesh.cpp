#include "mesh.h"

#include <algorithm>
#include <cmath>

#include "cell_topology.h"
#include "cell_split.h"
#include "error.h"
#include "orientation.h"

namespace umvr {

Bounds Mesh::bounds() const {
  Bounds b;
  for (const Vec3& p : points) b.add(p);
  return b;
}

std::pair<double, double> Mesh::scalarRange() const {
  if (scalars.empty()) return {0.0, 0.0};
  auto [lo, hi] = std::minmax_element(scalars.begin(), scalars.end());
  return {*lo, *hi};
}

std::size_t Mesh::bytes() const {
  return points.capacity() * sizeof(Vec3) + scalars.capacity() * sizeof(double) +
         cells.capacity() * sizeof(std::uint32_t);
}

double tetVolume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a));
}

double cellVolume(const Mesh& mesh, std::size_t c) {
  const std::uint32_t* v = mesh.cell(c);
  const auto& P = mesh.points;
  if (mesh.cellType == CellType::Tet) return tetVolume6(P[v[0]], P[v[1]], P[v[2]], P[v[3]]) / 6.0;
  double vol = 0;
  for (const auto& t : kHexSixTets) vol += tetVolume6(P[v[t[0]]], P[v[t[1]]], P[v[t[2]]], P[v[t[3]]]);
  return vol / 6.0;
}

void finalizeMesh(Mesh& mesh, const std::string& source) {
  if (mesh.points.empty()) throw inputError(source, 0, "mesh has no vertices");
  if (mesh.scalars.size() != mesh.points.size())
    throw inputError(source, 0, "scalar count " + std::to_string(mesh.scalars.size()) +
                                    " differs from vertex count " + std::to_string(mesh.points.size()));
  if (mesh.cells.empty()) throw inputError(source, 0, "mesh has no cells");
  if (mesh.cells.size() % std::size_t(mesh.stride()) != 0)
    throw inputError(source, 0, "cell index list is not a multiple of the cell size");
  if (mesh.points.size() > 0xffffffffull) throw inputError(source, 0, "too many vertices for uint32 indices");
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    if (!isFinite(mesh.points[i]))
      throw inputError(source, 0, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    if (!std::isfinite(mesh.scalars[i]))
      throw inputError(source, 0, "vertex " + std::to_string(i) + " has a non-finite scalar");
  }
  const std::size_t n = mesh.points.size();
  for (std::size_t c = 0; c < mesh.cellCount(); ++c)
    for (int k = 0; k < mesh.stride(); ++k)
      if (mesh.cell(c)[k] >= n)
        throw inputError(source, 0, "cell " + std::to_string(c) + " refers to vertex " +
                                        std::to_string(mesh.cell(c)[k]) + " but there are only " +
                                        std::to_string(n) + " vertices");
  checkDistinctIds(mesh, source);
  mesh.zeroVolumeCells = 0;
  mesh.reorientedCells = 0;
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const int sign = cellVolumeSign(mesh, c);
    if (sign == 0) {
      ++mesh.zeroVolumeCells;
      continue;
    }
    if (sign > 0) continue;
    std::uint32_t* v = mesh.cells.data() + c * std::size_t(mesh.stride());
    if (mesh.cellType == CellType::Tet) {
      std::swap(v[2], v[3]);
    } else {
      for (int k = 0; k < 4; ++k) std::swap(v[k], v[k + 4]);
    }
    ++mesh.reorientedCells;
  }
  if (mesh.label.empty()) mesh.label = source;
}

}  // namespace umvr
