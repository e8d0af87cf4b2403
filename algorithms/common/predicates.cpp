#include "predicates.h"

#include <cmath>

namespace umvr {
namespace {

// Error-free transformations (Knuth, Dekker): x + y = s + e and x * y = p + e exactly.
inline void twoSum(double x, double y, double& s, double& e) {
  s = x + y;
  const double bv = s - x;
  e = (x - (s - bv)) + (y - bv);
}
inline void twoProd(double x, double y, double& p, double& e) {
  p = x * y;
  e = std::fma(x, y, -p);
}

// Add a double to a nonoverlapping expansion (Shewchuk's Grow-Expansion), in place.
inline int grow(double* e, int n, double b) {
  double q = b;
  for (int i = 0; i < n; ++i) {
    double s, err;
    twoSum(q, e[i], s, err);
    e[i] = err;
    q = s;
  }
  e[n] = q;
  return n + 1;
}

}  // namespace

int orient2dExact(P2 a, P2 b, P2 c) {
  // (b - a) × (c - a) = bu*cv - bu*av - au*cv - bv*cu + bv*au + av*cu   (the au*av terms cancel)
  double terms[12];
  int k = 0;
  auto prod = [&](double x, double y, double sign) {
    double p, e;
    twoProd(x, y, p, e);
    terms[k++] = sign * p;
    terms[k++] = sign * e;
  };
  prod(b.u, c.v, 1);
  prod(b.u, a.v, -1);
  prod(a.u, c.v, -1);
  prod(b.v, c.u, -1);
  prod(b.v, a.u, 1);
  prod(a.v, c.u, 1);
  double ex[13];
  int n = 0;
  for (double t : terms) n = grow(ex, n, t);
  for (int i = n - 1; i >= 0; --i)
    if (ex[i] != 0) return ex[i] > 0 ? 1 : -1;
  return 0;
}

int edgeSideUnfiltered(P2 a, P2 b, P2 p, bool& degenerate) {
  if (const int s = twoCoincide(a, b, p) ? 0 : orient2dExact(a, b, p)) return s;  // orient2dSign past its filter
  degenerate = true;
  return perturbedSide(a, b);
}

int perturbedSide(P2 a, P2 b) {
  // (b - a) × (ε, εη) = ε((bu - au) η - (bv - av)): the sign of -(bv - av), else of (bu - au).
  if (b.v != a.v) return b.v > a.v ? -1 : 1;
  if (b.u != a.u) return b.u > a.u ? 1 : -1;
  return 0;
}

}  // namespace umvr
