#include "tetgen_mesher.h"

#include <tetgen.h>

#include <cstdio>
#include <string>
#include <vector>

#include "../../algorithms/common/error.h"

namespace umvr {
namespace {

// An xyz array for a tetgenio list: tetgenio frees its arrays with delete[].
REAL* newPointList(const std::vector<Vec3>& points) {
  REAL* list = new REAL[points.size() * 3];
  for (std::size_t i = 0; i < points.size(); ++i) {
    list[3 * i] = points[i].x;
    list[3 * i + 1] = points[i].y;
    list[3 * i + 2] = points[i].z;
  }
  return list;
}

}  // namespace

Mesh tetrahedralize(const Plc& plc, const TetgenOptions& options) {
  // tetgenio frees its arrays with delete[], so every array is allocated with new[].
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(plc.points.size());
  in.pointlist = newPointList(plc.points);
  in.numberoffacets = int(plc.facets.size());
  in.facetlist = new tetgenio::facet[plc.facets.size()];
  for (std::size_t f = 0; f < plc.facets.size(); ++f) {
    const PlcFacet& src = plc.facets[f];
    tetgenio::facet& dst = in.facetlist[f];
    tetgenio::init(&dst);
    dst.numberofpolygons = int(src.polygons.size());
    dst.polygonlist = new tetgenio::polygon[src.polygons.size()];
    for (std::size_t p = 0; p < src.polygons.size(); ++p) {
      tetgenio::polygon& poly = dst.polygonlist[p];
      tetgenio::init(&poly);
      poly.numberofvertices = int(src.polygons[p].size());
      poly.vertexlist = new int[src.polygons[p].size()];
      for (std::size_t k = 0; k < src.polygons[p].size(); ++k) poly.vertexlist[k] = src.polygons[p][k];
    }
    if (!src.holes.empty()) {
      dst.numberofholes = int(src.holes.size());
      dst.holelist = newPointList(src.holes);
    }
  }
  if (!plc.holes.empty()) {
    in.numberofholes = int(plc.holes.size());
    in.holelist = newPointList(plc.holes);
  }
  // p: PLC, z: zero-based, Q: quiet; q and a as asked.
  std::string switches = "pzQ";
  char number[64];
  if (options.radiusEdge > 0) {
    std::snprintf(number, sizeof number, "q%.6g", options.radiusEdge);
    switches += number;
  }
  if (options.maxVolume > 0) {
    std::snprintf(number, sizeof number, "a%.9g", options.maxVolume);
    switches += number;
  }
  tetgenbehavior behaviour;
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  if (!behaviour.parse_commandline(buffer.data())) throw InputError("umvr-gen: bad TetGen switches " + switches);
  try {
    ::tetrahedralize(&behaviour, &in, &out);
  } catch (int code) {
    throw InputError("umvr-gen: TetGen failed (code " + std::to_string(code) + ") on " + plc.description);
  }
  Mesh m;
  m.cellType = CellType::Tet;
  m.points.reserve(std::size_t(out.numberofpoints));
  for (int i = 0; i < out.numberofpoints; ++i)
    m.points.push_back({out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]});
  m.scalars.assign(m.points.size(), 0.0);
  m.cells.reserve(std::size_t(out.numberoftetrahedra) * 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) m.cells.push_back(std::uint32_t(out.tetrahedronlist[t * out.numberofcorners + k]));
  return m;
}

}  // namespace umvr
