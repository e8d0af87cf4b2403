// Convert a umvr mesh (binary legacy VTK as umvr writes it: POINTS double, CELLS of 4 uint32,
// POINT_DATA double scalars; or a ZSweep/VF-Ray .off: "nV nT / x y z s ... / a b c d ...")
// plus a umvr transfer function (lines "s r g b tau", '#' comments, data units) into what the
// authors' codes read:
//   OUT.off   nV nT, "x y z s" per vertex, "a b c d" per tet            (VF-Ray and ZSweep)
//   OUT.con   VF-Ray's connectivity file: #boundary faces, nT, then per tet the tet across
//             face f (face f = local vertices f, f+1, f+2 mod 4; itself on the boundary)
//   OUT.tf    VF-Ray's 256-entry TF: "r g b a", a = tau * maxEdgeLength (world), because the
//             authors' kernel uses optical depth a * dz / maxEdgeLength in its normalized units
//   OUT.zstf  ZSweep's TF: %opacity "i o", %voxel "i r g b" with o = tau*Z, rgb = colour*tau*Z,
//             Z = the mesh's z extent (ZSweep scales the mesh so that z spans 1)
//   OUT.view  the bounding box, the maximum edge, and the umvr --center/--width that put pixel
//             centres where each peer puts them (VF-Ray: max half-extent; ZSweep: half diagonal)
// Usage: vtk2peer MESH.vtk|MESH.off TF.tf OUTBASE
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

struct Mesh {
  std::vector<double> xyz, s;
  std::vector<uint32_t> tets;
};

static double be64(const unsigned char* p) {
  uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u = (u << 8) | p[i];
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}
static uint32_t be32(const unsigned char* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
}

static Mesh readVtk(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(f)), {});
  auto find = [&](const std::string& key, size_t from) {
    size_t p = data.find(key, from);
    if (p == std::string::npos) { std::cerr << "no " << key << "\n"; std::exit(2); }
    return p;
  };
  if (data.find("BINARY") == std::string::npos) { std::cerr << "binary VTK only\n"; std::exit(2); }
  Mesh m;
  size_t p = find("POINTS ", 0);
  size_t eol = data.find('\n', p);
  size_t n = std::stoul(data.substr(p + 7));
  if (data.substr(p, eol - p).find("double") == std::string::npos) { std::cerr << "double points only\n"; std::exit(2); }
  const unsigned char* b = (const unsigned char*)data.data() + eol + 1;
  m.xyz.resize(3 * n);
  for (size_t i = 0; i < 3 * n; ++i) m.xyz[i] = be64(b + 8 * i);
  p = find("CELLS ", eol + 1 + 24 * n);
  eol = data.find('\n', p);
  size_t cells = std::stoul(data.substr(p + 6));
  b = (const unsigned char*)data.data() + eol + 1;
  m.tets.resize(4 * cells);
  for (size_t c = 0; c < cells; ++c) {
    if (be32(b + 20 * c) != 4) { std::cerr << "tetrahedra only\n"; std::exit(2); }
    for (int k = 0; k < 4; ++k) m.tets[4 * c + k] = be32(b + 20 * c + 4 + 4 * k);
  }
  p = find("LOOKUP_TABLE", eol + 1 + 20 * cells);
  eol = data.find('\n', p);
  b = (const unsigned char*)data.data() + eol + 1;
  m.s.resize(n);
  for (size_t i = 0; i < n; ++i) m.s[i] = be64(b + 8 * i);
  return m;
}

static Mesh readOff(const std::string& path) {
  std::ifstream f(path);
  Mesh m;
  size_t n, c;
  f >> n >> c;
  m.xyz.resize(3 * n);
  m.s.resize(n);
  for (size_t i = 0; i < n; ++i) f >> m.xyz[3 * i] >> m.xyz[3 * i + 1] >> m.xyz[3 * i + 2] >> m.s[i];
  m.tets.resize(4 * c);
  for (size_t i = 0; i < 4 * c; ++i) f >> m.tets[i];
  if (!f) { std::cerr << "bad off " << path << "\n"; std::exit(2); }
  return m;
}

struct Tf {
  std::vector<std::array<double, 5>> pts;
  std::array<double, 4> at(double s) const {  // r g b tau, linear, clamped
    if (s <= pts.front()[0]) return {pts.front()[1], pts.front()[2], pts.front()[3], pts.front()[4]};
    if (s >= pts.back()[0]) return {pts.back()[1], pts.back()[2], pts.back()[3], pts.back()[4]};
    for (size_t i = 1; i < pts.size(); ++i)
      if (s <= pts[i][0]) {
        double t = (s - pts[i - 1][0]) / (pts[i][0] - pts[i - 1][0]);
        std::array<double, 4> r;
        for (int k = 0; k < 4; ++k) r[k] = pts[i - 1][k + 1] + t * (pts[i][k + 1] - pts[i - 1][k + 1]);
        return r;
      }
    return {0, 0, 0, 0};
  }
};

static Tf readTf(const std::string& path) {
  std::ifstream f(path);
  Tf tf;
  std::string line;
  while (std::getline(f, line)) {
    size_t h = line.find('#');
    if (h != std::string::npos) line.resize(h);
    std::istringstream is(line);
    std::array<double, 5> p;
    if (is >> p[0] >> p[1] >> p[2] >> p[3] >> p[4]) tf.pts.push_back(p);
  }
  if (tf.pts.empty()) { std::cerr << "empty tf\n"; std::exit(2); }
  std::sort(tf.pts.begin(), tf.pts.end());
  return tf;
}

int main(int argc, char** argv) {
  if (argc != 4) { std::cerr << "usage: vtk2peer MESH.vtk|MESH.off TF.tf OUTBASE\n"; return 1; }
  std::string in = argv[1], base = argv[3];
  Mesh m = in.size() > 4 && in.substr(in.size() - 4) == ".vtk" ? readVtk(in) : readOff(in);
  Tf tf = readTf(argv[2]);
  const size_t n = m.s.size(), c = m.tets.size() / 4;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double smin = INFINITY, smax = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], m.xyz[3 * i + k]), hi[k] = std::max(hi[k], m.xyz[3 * i + k]);
    smin = std::min(smin, m.s[i]);
    smax = std::max(smax, m.s[i]);
  }
  // .off
  {
    FILE* f = std::fopen((base + ".off").c_str(), "w");
    std::fprintf(f, "%zu\n%zu\n", n, c);
    for (size_t i = 0; i < n; ++i)
      std::fprintf(f, "%.9g %.9g %.9g %.9g\n", m.xyz[3 * i], m.xyz[3 * i + 1], m.xyz[3 * i + 2], m.s[i]);
    for (size_t t = 0; t < c; ++t)
      std::fprintf(f, "%u %u %u %u\n", m.tets[4 * t], m.tets[4 * t + 1], m.tets[4 * t + 2], m.tets[4 * t + 3]);
    std::fclose(f);
  }
  // .con: match faces by their sorted vertex triple
  size_t boundary = 0;
  {
    struct F { uint32_t a, b, c, tet, face; };
    std::vector<F> faces;
    faces.reserve(4 * c);
    for (size_t t = 0; t < c; ++t)
      for (uint32_t f = 0; f < 4; ++f) {
        uint32_t v[3] = {m.tets[4 * t + f], m.tets[4 * t + ((f + 1) & 3)], m.tets[4 * t + ((f + 2) & 3)]};
        std::sort(v, v + 3);
        faces.push_back({v[0], v[1], v[2], uint32_t(t), f});
      }
    std::sort(faces.begin(), faces.end(), [](const F& x, const F& y) {
      return std::tie(x.a, x.b, x.c, x.tet) < std::tie(y.a, y.b, y.c, y.tet);
    });
    std::vector<uint32_t> con(4 * c);
    for (size_t t = 0; t < c; ++t)
      for (int f = 0; f < 4; ++f) con[4 * t + f] = uint32_t(t);
    for (size_t i = 0; i < faces.size();) {
      size_t j = i + 1;
      while (j < faces.size() && faces[j].a == faces[i].a && faces[j].b == faces[i].b && faces[j].c == faces[i].c) ++j;
      if (j - i == 2) {
        con[4 * faces[i].tet + faces[i].face] = faces[i + 1].tet;
        con[4 * faces[i + 1].tet + faces[i + 1].face] = faces[i].tet;
      } else if (j - i == 1) {
        ++boundary;
      } else {
        std::cerr << "non-manifold face shared by " << (j - i) << " tets\n";
        return 2;
      }
      i = j;
    }
    FILE* f = std::fopen((base + ".con").c_str(), "w");
    std::fprintf(f, "%zu\n%zu\n", boundary, c);
    for (size_t t = 0; t < c; ++t) std::fprintf(f, "%u %u %u %u\n", con[4 * t], con[4 * t + 1], con[4 * t + 2], con[4 * t + 3]);
    std::fclose(f);
  }
  double maxEdge = 0;
  for (size_t t = 0; t < c; ++t)
    for (int a = 0; a < 4; ++a)
      for (int b2 = a + 1; b2 < 4; ++b2) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
          double d = m.xyz[3 * m.tets[4 * t + a] + k] - m.xyz[3 * m.tets[4 * t + b2] + k];
          d2 += d * d;
        }
        maxEdge = std::max(maxEdge, std::sqrt(d2));
      }
  // VF-Ray .tf: entry k is used for normalized scalar in [k/255, (k+1)/255)
  {
    FILE* f = std::fopen((base + ".tf").c_str(), "w");
    std::fprintf(f, "256\n");
    for (int k = 0; k < 256; ++k) {
      double sn = std::min(1.0, (k + 0.5) / 255.0);
      auto v = tf.at(smin + sn * (smax - smin));
      std::fprintf(f, "%.9g %.9g %.9g %.9g\n", v[0], v[1], v[2], v[3] * maxEdge);
    }
    std::fclose(f);
  }
  // ZSweep TF: ZSweep maps the scalar to [0,255] and integrates emission c (0..255 per unit of
  // its normalized z) and opacity o per unit; umvr emits colour*tau per world unit.
  const double Z = hi[2] - lo[2];
  {
    FILE* f = std::fopen((base + ".zstf").c_str(), "w");
    std::fprintf(f, "# from %s\n%%opacity\n", argv[2]);
    for (int k = 0; k < 256; ++k) std::fprintf(f, "%d %.9g\n", k, tf.at(smin + k / 255.0 * (smax - smin))[3] * Z);
    std::fprintf(f, "%%voxel\n");
    for (int k = 0; k < 256; ++k) {
      auto v = tf.at(smin + k / 255.0 * (smax - smin));
      std::fprintf(f, "%d %.9g %.9g %.9g\n", k, v[0] * v[3] * Z, v[1] * v[3] * Z, v[2] * v[3] * Z);
    }
    std::fclose(f);
  }
  {
    double ctr[3], h[3];
    for (int k = 0; k < 3; ++k) ctr[k] = 0.5 * (lo[k] + hi[k]), h[k] = 0.5 * (hi[k] - lo[k]);
    double rv = std::max(h[0], std::max(h[1], h[2]));      // VF-Ray: image spans +-rv at pixel centres 0 and W-1
    double rz = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);  // ZSweep: half diagonal
    FILE* f = std::fopen((base + ".view").c_str(), "w");
    std::fprintf(f, "vertices %zu tets %zu boundaryFaces %zu\n", n, c, boundary);
    std::fprintf(f, "bbox %.9g %.9g %.9g  %.9g %.9g %.9g\nscalar %.9g %.9g\nmaxEdge %.9g\n", lo[0], lo[1], lo[2], hi[0],
                 hi[1], hi[2], smin, smax, maxEdge);
    std::fprintf(f, "center %.9g,%.9g,%.9g\n", ctr[0], ctr[1], ctr[2]);
    std::fprintf(f, "vfrayHalfWidth %.12g\nzsweepHalfWidth %.12g\n", rv, rz);
    std::fclose(f);
  }
  std::fprintf(stderr, "%s: %zu vertices, %zu tets, %zu boundary faces, max edge %g\n", base.c_str(), n, c, boundary, maxEdge);
  return 0;
}
