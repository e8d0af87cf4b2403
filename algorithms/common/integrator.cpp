#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "error.h"

namespace umvr {
namespace {

constexpr double kSqrtPi = 1.7724538509055160273;

// erfcx(x) = exp(x²) erfc(x) for x >= 0.
double erfcx(double x) {
  if (x < 25.0) return std::exp(x * x) * std::erfc(x);
  // Asymptotic series 1/(x√π) Σ (-1)^n (2n-1)!! / (2x²)^n; at x >= 25 eight terms give < 1e-20.
  const double y = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 8; ++n) {
    term *= -(2.0 * n - 1.0) * y;
    sum += term;
  }
  return sum / (x * kSqrtPi);
}

// Dawson's integral F(x) = exp(-x²) ∫₀ˣ exp(t²) dt for x >= 0.
double dawson(double x) {
  if (x < 6.5) {
    // ∫₀ˣ exp(t²) dt = Σ x^(2n+1) / (n! (2n+1)): all terms positive, so no cancellation.
    const double x2 = x * x;
    double power = x, sum = x;  // power = x^(2n+1)/n!
    for (int n = 1; n < 400; ++n) {
      power *= x2 / n;
      const double term = power / (2 * n + 1);
      sum += term;
      if (term < sum * 1e-17) break;
    }
    return std::exp(-x2) * sum;
  }
  // Asymptotic series 1/(2x) Σ (2n-1)!! / (2x²)^n; at x >= 6.5 the terms shrink to < 1e-17
  // before they start to grow.
  const double y = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < 40; ++n) {
    term *= (2.0 * n - 1.0) * y;
    sum += term;
    if (term < 1e-18) break;
  }
  return sum / (2.0 * x);
}

// Small a, b: ∫₀¹ exp(-q(u)) du with q = a u + c u², c = (b - a) / 2, expanded in powers of
// q; |q| <= max(a, b) < 0.05. With the moments M_n = ∫₀¹ q^n du = Σ_k C(n,k) a^k c^(n-k) /
// (2n - k + 1), Psi = Σ_n (-1)^n M_n / n! is a polynomial in (a, c); so are 1 - Psi and
// Psi - zeta (zeta = exp(-(a + c)) = Σ_n (-1)^n (a + c)^n / n!), the colour weights, summed
// from their own coefficients so that thin segments keep their relative accuracy (both
// differences would cancel catastrophically in double). Both weights exceed max(a, b) / 6,
// so dropping the terms from q^9 on leaves a relative error below 6 · 0.05^8 / 9! = 6.5e-17.
// The coefficients are compile-time constants, stored in pairs (1 - Psi, Psi - zeta) and
// evaluated together by Horner's rule, fully unrolled: 44 two-wide multiply-adds, no
// division, no call.
constexpr int kSeriesOrder = 8;
constexpr int kSeriesTerms = (kSeriesOrder + 1) * (kSeriesOrder + 2) / 2;

// Both weights' coefficients, in the order Horner's rule reads them: for k = order..0 (the
// power of a), j = order - k..0 (the power of c).
struct SeriesCoefficients {
  WeightPair t[kSeriesTerms];
};

constexpr SeriesCoefficients makeSeriesCoefficients() {
  double front[kSeriesOrder + 1][kSeriesOrder + 1] = {};  // [k][j]: coefficient of a^k c^j in 1 - Psi
  double back[kSeriesOrder + 1][kSeriesOrder + 1] = {};   // in Psi - zeta
  double fact = 1.0;                                      // (-1)^n / n!
  for (int n = 1; n <= kSeriesOrder; ++n) {
    fact *= -1.0 / n;
    double binom = 1.0;  // C(n, k)
    for (int k = 0; k <= n; ++k) {
      const int j = n - k, d = 2 * n - k + 1;
      const double w = fact * binom;
      front[k][j] = -w / d;
      back[k][j] = -w * (d - 1) / d;  // w (1 / d - 1)
      binom = binom * (n - k) / (k + 1);
    }
  }
  SeriesCoefficients s{};
  int i = 0;
  for (int k = kSeriesOrder; k >= 0; --k)
    for (int j = kSeriesOrder - k; j >= 0; --j) s.t[i++] = WeightPair{front[k][j], back[k][j]};
  return s;
}

constexpr SeriesCoefficients kSeries = makeSeriesCoefficients();

}  // namespace

WeightPair seriesWeights(double a, double c) {
  const WeightPair va = {a, a}, vc = {c, c};
  WeightPair sum = {0.0, 0.0};
  int i = 0;
#pragma GCC unroll 16
  for (int k = kSeriesOrder; k >= 0; --k) {
    WeightPair q = {0.0, 0.0};
#pragma GCC unroll 16
    for (int j = kSeriesOrder - k; j >= 0; --j) q = q * vc + kSeries.t[i++];
    sum = sum * va + q;
  }
  return sum;
}

namespace {

double psiSeries(double a, double b) { return 1.0 - seriesWeights(a, 0.5 * (b - a))[0]; }

}  // namespace

double psiExact(double a, double b) {
  if (a < 0) a = 0;
  if (b < 0) b = 0;
  if (a + b < kSeriesDepth) return psiSeries(a, b);
  const double zeta = std::exp(-0.5 * (a + b));
  if (a == b) return -std::expm1(-a) / a;
  if (b > a) {
    const double k = 0.5 * (b - a), sk = std::sqrt(k);
    const double x0 = a / (2 * sk), x1 = b / (2 * sk);
    return kSqrtPi / (2 * sk) * (erfcx(x0) - zeta * erfcx(x1));
  }
  const double m = 0.5 * (a - b), sm = std::sqrt(m);
  const double y0 = a / (2 * sm), y1 = b / (2 * sm);
  return (dawson(y0) - zeta * dawson(y1)) / sm;
}

IntegratorKind parseIntegrator(const std::string& n) {
  if (n == "exact") return IntegratorKind::Exact;
  if (n == "psi512") return IntegratorKind::Psi512;
  if (n == "psi1024") return IntegratorKind::Psi1024;
  if (n == "average") return IntegratorKind::Average;
  if (n == "midpoint") return IntegratorKind::Midpoint;
  throw InputError("--integrator: unknown integrator '" + n + "' (exact, psi512, psi1024, average, midpoint)");
}

const char* integratorName(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::Exact: return "exact";
    case IntegratorKind::Psi512: return "psi512";
    case IntegratorKind::Psi1024: return "psi1024";
    case IntegratorKind::Average: return "average";
    case IntegratorKind::Midpoint: return "midpoint";
  }
  return "?";
}

Integrator::Integrator(IntegratorKind kind, TransferFunction tf, bool earlyTermination)
    : kind_(kind),
      tf_(std::move(tf)),
      earlyTermination_(earlyTermination),
      terminationAlpha_(earlyTermination ? 0.999 : 2.0) {
  const auto& P = tf_.points();
  const TfSample zero{0, 0, 0, 0};
  intervals_.push_back({P.front().s, {P.front().r, P.front().g, P.front().b, P.front().tau}, zero});
  breaks_.push_back(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < P.size(); ++k) {
    breaks_.push_back(P[k].s);
    const TfPoint& lo = P[k];
    Interval iv{lo.s, {lo.r, lo.g, lo.b, lo.tau}, zero};
    if (k + 1 < P.size() && P[k + 1].s > lo.s) {
      const TfPoint& hi = P[k + 1];
      const double w = 1.0 / (hi.s - lo.s);
      iv.slope = {(hi.r - lo.r) * w, (hi.g - lo.g) * w, (hi.b - lo.b) * w, (hi.tau - lo.tau) * w};
    }
    intervals_.push_back(iv);
  }
  breaks_.push_back(std::numeric_limits<double>::quiet_NaN());
  if (kind == IntegratorKind::Psi512 || kind == IntegratorKind::Psi1024) {
    tableSize_ = kind == IntegratorKind::Psi512 ? 512 : 1024;
    const int n = tableSize_;
    table_.resize(std::size_t(n) * n);
    auto x = [n](int i) {  // gamma_i = i / (n - 1); x = gamma / (1 - gamma), infinite at the end
      const double g = double(i) / (n - 1);
      return g >= 1.0 ? INFINITY : g / (1.0 - g);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double a = x(i), b = x(j);
        table_[std::size_t(j) * n + i] = (std::isinf(a) || std::isinf(b)) ? 0.0f : float(psiExact(a, b));
      }
  }
}

WeightPair closedFormWeights(double ta, double tb, double zeta) {
  const double ps = psiExact(ta, tb);
  return WeightPair{1.0 - ps, ps - zeta};
}

}  // namespace umvr
