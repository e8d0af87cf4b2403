// PLOT3D single-grid files as the NASA NAS datasets (Blunt Fin, LOx Post) are stored:
// big-endian, float32, 3-D, no grid-count header and no Fortran record markers (refused
// with a message that says so).
//   XYZ: int32 ni nj nk, float X[N], Y[N], Z[N] (i fastest), optionally int32 IBLANK[N];
//        which one is decided by the size (12 + 12N or 12 + 16N bytes).
//   Q:   int32 ni nj nk, float fsmach alpha re time, float Q[5][N] (density, x/y/z momentum,
//        stagnation energy).
// Both may carry trailing zero bytes (the NAS files are padded to 512-byte blocks); any
// other trailing byte is an error. IBLANK is read and ignored: the paper's counts keep
// every cell. Each hex (i, j, k) becomes 5 tets with parity (i+j+k) % 2, so neighbouring
// hexes split their shared quad along the same diagonal, or stays a hex.
#include <cmath>

#include "error.h"
#include "mesh_io.h"
#include "synthetic.h"
#include "text_reader.h"

namespace umvr {
namespace {

std::string offsetText(std::size_t at) { return "byte offset " + std::to_string(at) + ": "; }

// ni nj nk from the first 12 bytes; N = ni*nj*nk, or a clear error.
std::uint64_t readDims(std::string_view b, const std::string& src, std::int32_t dims[3]) {
  if (b.empty()) throw inputError(src, 0, "empty file");
  if (b.size() < 12) throw inputError(src, 0, "truncated: " + std::to_string(b.size()) + " bytes, the header ni nj nk needs 12");
  // Fortran unformatted files put each record between two copies of its byte length: 12
  // around "ni nj nk", or 4 around a grid count. Say so instead of misreading the length.
  for (const bool big : {true, false}) {
    auto word = [&](std::size_t at) {
      std::uint32_t w = 0;
      for (int k = 0; k < 4; ++k)
        w |= std::uint32_t(static_cast<unsigned char>(b[at + std::size_t(k)])) << (big ? 8 * (3 - k) : 8 * k);
      return w;
    };
    const std::uint32_t first = word(0);
    if ((first == 4 || first == 12) && b.size() >= 8 + first && word(4 + first) == first)
      throw inputError(src, 0, "the file has Fortran record markers (the record length " + std::to_string(first) +
                                   " before and after the " + (first == 4 ? "grid count" : "header ni nj nk") +
                                   "); only plain binary PLOT3D without markers is read: write it with "
                                   "access='stream' or strip the 4-byte markers");
  }
  static const char* kAxis[3] = {"ni", "nj", "nk"};
  std::uint64_t n = 1;
  for (int a = 0; a < 3; ++a) {
    dims[a] = io::loadBigI32(b.data() + 4 * a);
    if (dims[a] < 2) {
      const std::int32_t little = std::int32_t(std::uint32_t(static_cast<unsigned char>(b[4 * a])) |
                                               std::uint32_t(static_cast<unsigned char>(b[4 * a + 1])) << 8 |
                                               std::uint32_t(static_cast<unsigned char>(b[4 * a + 2])) << 16 |
                                               std::uint32_t(static_cast<unsigned char>(b[4 * a + 3])) << 24);
      throw inputError(src, 0, offsetText(4 * a) + kAxis[a] + " = " + std::to_string(dims[a]) +
                                   " (need at least 2 points per axis" +
                                   (little >= 2 && little < (1 << 24) ? "; the file may be little-endian (big-endian only)" : "") +
                                   ")");
    }
    // Saturate instead of overflowing: the caller compares N with the file size.
    if (__builtin_mul_overflow(n, std::uint64_t(dims[a]), &n)) n = UINT64_MAX;
  }
  return n;
}

void requireZeroTail(std::string_view b, std::size_t from, const std::string& src) {
  for (std::size_t i = from; i < b.size(); ++i)
    if (b[i] != 0)
      throw inputError(src, 0, offsetText(i) + "non-zero byte after the data (" + std::to_string(b.size() - from) +
                                   " trailing bytes; only zero padding is allowed)");
}

// " (the header reads as little-endian ...)" when the byte-swapped dimensions fit the file.
std::string littleEndianHint(std::string_view b) {
  std::uint64_t n = 1;
  for (int a = 0; a < 3; ++a) {
    std::uint32_t d = 0;
    for (int k = 3; k >= 0; --k) d = d << 8 | static_cast<unsigned char>(b[std::size_t(4 * a + k)]);
    if (d < 1 || d > (1u << 24)) return "";
    n *= d;
  }
  if (n > b.size() || 12 + 12 * n > b.size()) return "";
  return "; the header reads as a little-endian grid, which is not supported (big-endian only)";
}

std::string dimsText(const std::int32_t d[3]) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

}  // namespace

Mesh parsePlot3d(std::string_view xyz, const std::string& xyzSource, std::string_view q, const std::string& qSource,
                 const std::string& scalar, PlotSplit split) {
  int field = -1;  // Q array used directly, or -1 for velocity magnitude
  if (scalar.empty() || scalar == "density" || scalar == "q0") field = 0;
  else if (scalar == "velocity") field = -1;
  else if (scalar.size() == 2 && scalar[0] == 'q' && scalar[1] >= '0' && scalar[1] <= '4') field = scalar[1] - '0';
  else throw InputError("--scalar: '" + scalar + "' is not a PLOT3D scalar (density, velocity, q0..q4)");

  std::int32_t dims[3];
  const std::uint64_t n = readDims(xyz, xyzSource, dims);
  // Decide IBLANK by the size before touching (or allocating for) the arrays.
  if (n > xyz.size() / 12)
    throw inputError(xyzSource, 0, "truncated: a " + dimsText(dims) + " grid needs at least 12 + 12*" + std::to_string(n) +
                                       " bytes, the file has " + std::to_string(xyz.size()) + littleEndianHint(xyz));
  const std::uint64_t plain = 12 + 12 * n, blanked = 12 + 16 * n;
  if (xyz.size() < plain)
    throw inputError(xyzSource, 0, "truncated: a " + dimsText(dims) + " grid needs " + std::to_string(plain) +
                                       " bytes, the file has " + std::to_string(xyz.size()));
  bool iblank = false;
  if (xyz.size() == blanked) {
    iblank = true;
  } else if (xyz.size() > blanked) {
    // Either IBLANK + padding or plain + padding: the 4N bytes after X, Y, Z decide.
    bool zero = true;
    for (std::size_t i = std::size_t(plain); i < std::size_t(blanked) && zero; ++i) zero = xyz[i] == 0;
    iblank = !zero;
    requireZeroTail(xyz, std::size_t(iblank ? blanked : plain), xyzSource);
  } else {
    requireZeroTail(xyz, std::size_t(plain), xyzSource);
  }
  if (n > 0xffffffffull) throw inputError(xyzSource, 0, "grid " + dimsText(dims) + " has too many points");

  std::int32_t qDims[3];
  const std::uint64_t qn = readDims(q, qSource, qDims);
  if (qDims[0] != dims[0] || qDims[1] != dims[1] || qDims[2] != dims[2])
    throw inputError(qSource, 0, offsetText(0) + "Q grid " + dimsText(qDims) + " does not match the XYZ grid " +
                                     dimsText(dims) + " of " + xyzSource);
  const std::uint64_t qBytes = 12 + 16 + 20 * qn;  // qn == n, bounded by the XYZ size
  if (q.size() < qBytes)
    throw inputError(qSource, 0, "truncated: a " + dimsText(dims) + " Q file needs " + std::to_string(qBytes) +
                                     " bytes, the file has " + std::to_string(q.size()));
  requireZeroTail(q, std::size_t(qBytes), qSource);
  for (int h = 0; h < 4; ++h) {
    const float v = io::loadBigF32(q.data() + 12 + 4 * h);
    static const char* kName[4] = {"fsmach", "alpha", "re", "time"};
    if (!std::isfinite(v)) throw inputError(qSource, 0, offsetText(12 + 4 * h) + kName[h] + " is not finite");
  }

  Mesh m;
  m.points.resize(std::size_t(n));
  m.scalars.resize(std::size_t(n));
  static const char* kCoord[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = 12 + 4 * (std::size_t(a) * std::size_t(n) + i);
      const double v = io::loadBigF32(xyz.data() + at);
      if (!std::isfinite(v))
        throw inputError(xyzSource, 0, offsetText(at) + kCoord[a] + " of point " + std::to_string(i) + " is not finite");
      (a == 0 ? m.points[i].x : a == 1 ? m.points[i].y : m.points[i].z) = v;
    }
  (void)iblank;
  static const char* kField[5] = {"density", "x-momentum", "y-momentum", "z-momentum", "energy"};
  auto qAt = [&](int f, std::size_t i) {
    const std::size_t at = 28 + 4 * (std::size_t(f) * std::size_t(n) + i);
    const double v = io::loadBigF32(q.data() + at);
    if (!std::isfinite(v))
      throw inputError(qSource, 0, offsetText(at) + std::string(kField[f]) + " at point " + std::to_string(i) + " is not finite");
    return v;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (field >= 0) {
      m.scalars[i] = qAt(field, i);
      continue;
    }
    const double rho = qAt(0, i), mx = qAt(1, i), my = qAt(2, i), mz = qAt(3, i);
    if (rho == 0)
      throw inputError(qSource, 0, offsetText(28 + 4 * i) + "density is 0 at point " + std::to_string(i) +
                                       ", so the velocity is undefined");
    m.scalars[i] = std::sqrt(mx * mx + my * my + mz * mz) / rho;
    if (!std::isfinite(m.scalars[i]))
      throw inputError(qSource, 0, "velocity at point " + std::to_string(i) + " is not finite");
  }

  const std::uint32_t ni = std::uint32_t(dims[0]), nj = std::uint32_t(dims[1]), nk = std::uint32_t(dims[2]);
  auto vid = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return (k * nj + j) * ni + i; };
  const std::size_t hexes = std::size_t(ni - 1) * (nj - 1) * (nk - 1);
  m.cellType = split == PlotSplit::Hex ? CellType::Hex : CellType::Tet;
  m.cells.reserve(hexes * (split == PlotSplit::Hex ? 8 : 20));
  for (std::uint32_t k = 0; k + 1 < nk; ++k)
    for (std::uint32_t j = 0; j + 1 < nj; ++j)
      for (std::uint32_t i = 0; i + 1 < ni; ++i) {
        const std::uint32_t h[8] = {vid(i, j, k),         vid(i + 1, j, k),         vid(i + 1, j + 1, k),
                                    vid(i, j + 1, k),     vid(i, j, k + 1),         vid(i + 1, j, k + 1),
                                    vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1)};
        if (split == PlotSplit::Hex) m.cells.insert(m.cells.end(), h, h + 8);
        else splitHexTet5(h, int((i + j + k) % 2), m.cells);
      }
  finalizeMesh(m, xyzSource);
  m.label = xyzSource + " + " + qSource + " (" + (split == PlotSplit::Hex ? "hex" : "5 tets per hex") + ", " +
            (scalar.empty() ? "density" : scalar) + ")";
  return m;
}

}  // namespace umvr
