#include "use_set.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace umvr {

UseSet::UseSet(const Mesh& mesh, std::pmr::memory_resource* offsets, std::pmr::memory_resource* cells)
    : offsets_(mesh.points.size() + 1, 0, offsets), cells_(cells) {
  const int k = mesh.stride();
  for (std::size_t c = 0; c < mesh.cellCount(); ++c)
    for (int i = 0; i < k; ++i) ++offsets_[mesh.cell(c)[i] + 1];
  for (std::size_t v = 0; v < mesh.points.size(); ++v) offsets_[v + 1] += offsets_[v];
  cells_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c)
    for (int i = 0; i < k; ++i) cells_[fill[mesh.cell(c)[i]]++] = std::uint32_t(c);
}

std::uint64_t UseSet::bytes() const { return offsetBytes() + cellBytes(); }

bool cellHasTriangle(const Mesh& mesh, std::uint32_t c, const Tri& t) {
  const std::uint32_t* v = mesh.cell(c);
  const int k = mesh.stride();
  auto has = [&](std::uint32_t x) { return std::find(v, v + k, x) != v + k; };
  if (!has(t[0]) || !has(t[1]) || !has(t[2])) return false;
  if (mesh.cellType == CellType::Tet) return true;
  const Tri key = sortedTri(t);
  Tri tris[12];
  cellTriangles(mesh, c, tris);
  for (const Tri& x : tris)
    if (sortedTri(x) == key) return true;
  return false;
}

std::uint32_t UseSet::neighbour(const Mesh& mesh, std::uint32_t from, const Tri& t) const {
  // Scan the shortest of the three Use_Sets; the other two vertices are the ones to find.
  auto size = [&](std::uint32_t v) { return offsets_[v + 1] - offsets_[v]; };
  int bi = 0;
  for (int i = 1; i < 3; ++i)
    if (size(t[i]) < size(t[bi])) bi = i;
  const std::uint32_t best = t[bi], o1 = t[(bi + 1) % 3], o2 = t[(bi + 2) % 3];
  if (mesh.cellType == CellType::Tet) {
    // A tet holding three vertices of a face has that face: test the other two against the
    // candidate's own four ids, all four at once (this scan is the cost of a face creation).
    const std::uint32_t* cellVertices = mesh.cells.data();
#if defined(__SSE2__)
    const __m128i w1 = _mm_set1_epi32(int(o1)), w2 = _mm_set1_epi32(int(o2));
    for (const std::uint32_t* c = begin(best); c != end(best); ++c) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cellVertices + std::size_t(*c) * 4));
      const int has1 = _mm_movemask_epi8(_mm_cmpeq_epi32(v, w1)), has2 = _mm_movemask_epi8(_mm_cmpeq_epi32(v, w2));
      if ((has1 != 0) & (has2 != 0) & (*c != from)) return *c;
    }
#else
    for (const std::uint32_t* c = begin(best); c != end(best); ++c) {
      const std::uint32_t* v = cellVertices + std::size_t(*c) * 4;
      const bool has1 = (v[0] == o1) | (v[1] == o1) | (v[2] == o1) | (v[3] == o1);
      const bool has2 = (v[0] == o2) | (v[1] == o2) | (v[2] == o2) | (v[3] == o2);
      if (has1 & has2 & (*c != from)) return *c;
    }
#endif
    return kNoCell;
  }
  for (const std::uint32_t* c = begin(best); c != end(best); ++c)
    if (*c != from && cellHasTriangle(mesh, *c, t)) return *c;
  return kNoCell;
}

}  // namespace umvr
