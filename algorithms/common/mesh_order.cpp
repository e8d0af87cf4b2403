#include "mesh_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "error.h"

namespace umvr {

MeshOrder parseMeshOrder(const std::string& text, const std::string& option) {
  if (text == "input") return MeshOrder::Input;
  if (text == "hilbert") return MeshOrder::Hilbert;
  throw InputError(option + ": expected input or hilbert, got '" + text + "'");
}

std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t top = 1u << (bits - 1);
  // Undo the excess work of the curve's rotations, from the top bit down.
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= p;
      } else {
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t, X[i] ^= t;
      }
    }
  }
  // Gray-encode.
  X[1] ^= X[0], X[2] ^= X[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (auto& c : X) c ^= t;
  // Interleave the transposed bits, most significant first.
  std::uint64_t h = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) h = (h << 1) | ((X[i] >> b) & 1u);
  return h;
}

namespace {

constexpr int kBits = 21;

// Hilbert keys of points on one cubic grid over `box` (cubic, so the curve's cells stay cubes).
class HilbertKeys {
 public:
  explicit HilbertKeys(const Bounds& box) : lo_(box.lo) {
    const Vec3 e = box.hi - box.lo;
    const double extent = std::max({e.x, e.y, e.z});
    scale_ = extent > 0 ? double((1u << kBits) - 1) / extent : 0.0;
  }
  std::uint64_t operator()(const Vec3& p) const {
    auto q = [this](double v, double lo) {
      const double s = std::floor((v - lo) * scale_);
      if (!(s >= 0)) return 0u;  // NaN when the extent overflows: every key equal, ids decide
      return std::uint32_t(std::clamp(s, 0.0, double((1u << kBits) - 1)));
    };
    return hilbertIndex(q(p.x, lo_.x), q(p.y, lo_.y), q(p.z, lo_.z), kBits);
  }

 private:
  Vec3 lo_;
  double scale_;
};

// Ids 0..n-1 sorted by key, ties by id.
std::vector<std::uint32_t> orderByKey(const std::vector<std::uint64_t>& keys) {
  std::vector<std::uint32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  return order;
}

}  // namespace

MeshRenumbering renumberAlongHilbert(Mesh& mesh) {
  const HilbertKeys key(mesh.bounds());
  const std::size_t nv = mesh.points.size(), nc = mesh.cellCount(), stride = std::size_t(mesh.stride());
  MeshRenumbering r;
  r.newVertexOfOld.resize(nv);
  std::iota(r.newVertexOfOld.begin(), r.newVertexOfOld.end(), 0u);
  if (mesh.cellType == CellType::Tet) {
    std::vector<std::uint64_t> keys(nv);
    for (std::size_t v = 0; v < nv; ++v) keys[v] = key(mesh.points[v]);
    const std::vector<std::uint32_t> oldOfNew = orderByKey(keys);
    std::vector<Vec3> points(nv);
    std::vector<double> scalars(nv);
    for (std::size_t n = 0; n < nv; ++n) {
      r.newVertexOfOld[oldOfNew[n]] = std::uint32_t(n);
      points[n] = mesh.points[oldOfNew[n]];
      scalars[n] = mesh.scalars[oldOfNew[n]];
    }
    mesh.points = std::move(points);
    mesh.scalars = std::move(scalars);
    for (auto& v : mesh.cells) v = r.newVertexOfOld[v];
  }
  std::vector<std::uint64_t> keys(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    Vec3 centroid{0, 0, 0};
    for (std::size_t k = 0; k < stride; ++k) centroid = centroid + mesh.points[mesh.cells[c * stride + k]];
    keys[c] = key(centroid * (1.0 / double(stride)));
  }
  r.oldCellOfNew = orderByKey(keys);
  std::vector<std::uint32_t> cells(mesh.cells.size());
  for (std::size_t n = 0; n < nc; ++n)
    std::copy_n(mesh.cells.begin() + std::ptrdiff_t(r.oldCellOfNew[n] * stride), stride,
                cells.begin() + std::ptrdiff_t(n * stride));
  mesh.cells = std::move(cells);
  return r;
}

void applyMeshOrder(Mesh& mesh, MeshOrder order) {
  if (order == MeshOrder::Hilbert) renumberAlongHilbert(mesh);
}

}  // namespace umvr
