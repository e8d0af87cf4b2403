// Mesh locality (issue 11): vertices and cells renumbered along a 3-D Hilbert curve once when
// a mesh is loaded, the same for every algorithm, so that cells met one after the other by a
// ray, and the vertices they share, tend to lie close in memory. Every derived structure
// (faces, neighbours, use sets, boundary) is built by each algorithm from the renumbered mesh.
// Off by default (`--mesh-order input`): ids decide tie orders (perturbed predicates, the
// ascending-id vertex order of face parameters), so images may differ
// in the last bits; ARCHITECTURE.md and algorithms/common/README.md have the measurements.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mesh.h"

namespace umvr {

enum class MeshOrder { Input, Hilbert };

// "input" or "hilbert"; InputError naming `option` otherwise.
MeshOrder parseMeshOrder(const std::string& text, const std::string& option = "--mesh-order");

// Position of the integer point (x, y, z), each below 2^bits (1 <= bits <= 21), along the 3-D
// Hilbert curve through the 2^(3·bits) points of the cube (Skilling's transposed form).
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits);

// What a renumbering did: new id of every old vertex, old id of every new cell.
struct MeshRenumbering {
  std::vector<std::uint32_t> newVertexOfOld;
  std::vector<std::uint32_t> oldCellOfNew;
};

// Renumber `mesh` in place: vertices by the Hilbert index of their position, cells by that of
// their centroid (ties by the old id), on one 2^21 grid over the mesh's bounding cube. A hex
// mesh keeps its vertex ids (the smallest id of a quad decides its diagonal, so new ids would
// change the cells' triangles) and only its cells are renumbered. Each cell keeps its own
// vertex order, so orientation and zero-volume counts are unchanged.
MeshRenumbering renumberAlongHilbert(Mesh& mesh);

// Apply `order` to a freshly loaded mesh (nothing for MeshOrder::Input).
void applyMeshOrder(Mesh& mesh, MeshOrder order);

}  // namespace umvr
