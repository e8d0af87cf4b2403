// The one ray integrator of the suite (ARCHITECTURE.md §2): emission–absorption (Max 1995),
// front to back, shared and non-virtual. An algorithm reports each segment (length, scalar
// at its front and back) and the integrator splits it at the transfer function's control
// points, integrates each linear piece and composites it.
//
// Integrators and their measured accuracy (max abs error of one piece's colour and alpha
// against `exact`, over 200,000 random pieces with D·tau in [0, 50] and colours in [0, 1];
// integrator_test.cpp re-measures these and fails if they are exceeded):
//   exact     closed-form Psi in double (erfcx for b > a, Dawson for b < a, and when
//             a + b < 0.05, nearly every piece of a frame, the two colour weights as one
//             order-8 polynomial by Horner's rule): relative error against adaptive
//             Gauss–Kronrod quadrature, printed by integrator_test, of Psi 1.9e-13 (bound
//             tested 1e-12), of the weights 1.5e-12 (1e-10), of whole segments through
//             steep ramps, jumps and 500 points 6.9e-11 (1e-9); algorithms/common/README.md
//   psi1024   1024² float table of Psi over gamma = x/(1+x), bilinear, alpha = 1 - exp(-x)
//             (exp inline, fast_exp.h; within 1.2e-16 of -expm1, tested): 1.15e-5
//   psi512    512² table: 4.7e-5
//   average   average colour and tau per piece: 0.48 (thick pieces; error -> 0 as D·tau -> 0)
//   midpoint  one transfer-function sample at the segment's mid scalar, no split at control
//             points (the cheap baseline; "one sample per piece" would equal `average` for
//             linear pieces): 0.67 on whole segments through a peaked transfer function
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fast_exp.h"
#include "transfer_function.h"

namespace umvr {

enum class IntegratorKind { Exact, Psi512, Psi1024, Average, Midpoint };

IntegratorKind parseIntegrator(const std::string& name);  // throws InputError
const char* integratorName(IntegratorKind kind);

// Premultiplied RGBA accumulated front to back.
struct Rgba {
  double r = 0, g = 0, b = 0, a = 0;
};

// Psi(a, b) = ∫₀¹ exp(-a u - (b - a) u² / 2) du with a = tau_f D, b = tau_b D (both >= 0).
double psiExact(double a, double b);

// `exact`'s colour weights of a piece, (1 - Psi, Psi - zeta) with zeta = exp(-(a + b) / 2): a
// vector of two doubles (GCC's and Clang's vector extension; plain SSE2 on x86-64), so that
// both are computed together.
using WeightPair = double __attribute__((vector_size(16)));
// For a + b < kSeriesDepth: a polynomial in (a, c = (b - a) / 2), no division, no call.
inline constexpr double kSeriesDepth = 0.05;
WeightPair seriesWeights(double a, double c);
// Otherwise, from psiExact and the caller's zeta.
WeightPair closedFormWeights(double a, double b, double zeta);

// Colour factor and alpha of one linear piece, for tests and tables.
struct PieceResult {
  double r, g, b, alpha;
};

// What a ray keeps between its segments: the back sample of the last one (scalar, its
// transfer-function interval and the sample there). Consecutive segments of a ray share that
// scalar (the face between two cells), so the next segment starts from it instead of
// searching and sampling again; a segment that does not start there is sampled afresh, so a
// stale carry costs time, never accuracy. One per ray, on the caller's stack.
struct SegmentCarry {
  double s = std::numeric_limits<double>::quiet_NaN();
  int k = -1;
  TfSample sample{0, 0, 0, 0};
};

// The control points one segment examines, counted (searching for its scalars' intervals and
// splitting at the points between them): tests bound a segment's work by the points it
// crosses, whatever the transfer function's size. NoWorkCount, the renderers', compiles to
// nothing.
struct NoWorkCount {
  void operator()() const {}
};
struct WorkCount {
  std::size_t steps = 0;
  void operator()() { ++steps; }
};

class Integrator {
 public:
  Integrator(IntegratorKind kind, TransferFunction tf, bool earlyTermination = false);

  IntegratorKind kind() const { return kind_; }
  const TransferFunction& transferFunction() const { return tf_; }
  bool earlyTermination() const { return earlyTermination_; }
  // A ray may stop once its alpha reaches this (never when early termination is off).
  double terminationAlpha() const { return terminationAlpha_; }
  bool done(const Rgba& px) const { return px.a >= terminationAlpha_; }
  std::size_t tableBytes() const { return table_.size() * sizeof(float); }

  // Integrate the segment of length `length` whose scalar goes linearly from sFront to
  // sBack, and composite it behind `px`. Returns the number of linear pieces. Called once per
  // cell step by every algorithm, out of line (forced inline into the walks it cost ME-Ray
  // 9 %: its loop's registers spill; results/perf.md, "Stop 16"). Its cost is one piece per
  // control point strictly inside the segment, plus a binary search (log2 of the points) when
  // sFront is not the carried scalar: never a scan of the whole transfer function.
  [[gnu::noinline]] int segment(double length, double sFront, double sBack, Rgba& px, SegmentCarry& carry) const {
    // The renderers' common case first: a table integrator, the front the carried back, the
    // back in the same interval (the tests are locateFrom's, NaN-safe): one piece, and so
    // little live state that this path needs no stack frame. The rest is the general path.
    if (tableSize_ != 0 && sFront == carry.s && length > 0 && sBack == sBack) {
      const int k = carry.k;
      const double* b = breakPoints();
      if (!(b[k + 1] <= sBack) && !(b[k] > sBack)) {
        const TfSample back = sampleIn(k, sBack);
        compositePiece(length, carry.sample, back, px);
        carry.s = sBack;
        carry.sample = back;
        return 1;
      }
    }
    NoWorkCount none;
    return segment(length, sFront, sBack, px, carry, none);
  }
  int segment(double length, double sFront, double sBack, Rgba& px) const {
    SegmentCarry carry;
    return segment(length, sFront, sBack, px, carry);
  }
  // The same, counting the control points examined into `count` (for tests).
  template <class Count>
  [[gnu::noinline]] int segment(double length, double sFront, double sBack, Rgba& px, SegmentCarry& carry,
                                Count& count) const;

  // One linear piece with front/back samples (inline: every segment composites at least one).
  [[gnu::always_inline]] PieceResult piece(double length, const TfSample& f, const TfSample& b) const;

 private:
  // Transfer-function interval k spans [points[k].s, points[k+1].s); -1 and n-1 are the
  // clamped ends. Values at s: value + slope * (s - s0).
  struct Interval {
    double s0;
    TfSample value, slope;
  };
  // The interval of s, searched from interval k (the neighbour's, usually the same one): one
  // step per control point between them.
  template <class Count>
  int locateFrom(int k, double s, Count& count) const {
    if (!(s == s)) return -1;  // NaN: as locate
    const double* b = breakPoints();  // NaN at -1 and n: each loop stops there with no bound test
    while (b[k + 1] <= s) ++k, count();
    while (b[k] > s) --k, count();
    return k;
  }
  // The interval of s: a scan of up to 8 points, else a binary search (std::upper_bound's,
  // written out so that its steps are counted).
  template <class Count>
  int locate(double s, Count& count) const {
    std::size_t k = 0;
    const std::size_t n = breaks_.size() - 2;
    const double* b = breakPoints();
    if (n <= 8) {
      while (k < n && b[k] <= s) ++k, count();
    } else {
      for (std::size_t len = n; len > 0; count()) {
        const std::size_t half = len / 2;
        if (s < b[k + half]) {
          len = half;
        } else {
          k += half + 1;
          len -= half + 1;
        }
      }
    }
    return int(k) - 1;  // -1: below the first control point
  }
  TfSample sampleIn(int k, double s) const {
    const Interval& iv = intervals_[std::size_t(k + 1)];
    const double t = s - iv.s0;
    return {iv.value.r + t * iv.slope.r, iv.value.g + t * iv.slope.g, iv.value.b + t * iv.slope.b,
            iv.value.tau + t * iv.slope.tau};
  }
  TfSample controlPoint(int k) const {
    const TfPoint& p = tf_.points()[std::size_t(k)];
    return {p.r, p.g, p.b, p.tau};
  }
  [[gnu::always_inline]] double psiTable(double a, double b) const;
  // Forced inline, with `piece`: left to itself GCC kept one of them out of line, a call,
  // register saves and a result through memory on every piece.
  [[gnu::always_inline]] void compositePiece(double length, const TfSample& f, const TfSample& b, Rgba& px) const {
    const PieceResult p = piece(length, f, b);
    const double t = 1.0 - px.a;
    px.r += t * p.r;
    px.g += t * p.g;
    px.b += t * p.b;
    px.a += t * p.alpha;
  }

  IntegratorKind kind_;
  TransferFunction tf_;
  bool earlyTermination_;
  double terminationAlpha_;  // tested after every cell step: one load and compare
  // The control points' scalars, between two NaNs: breakPoints()[k] is point k's, k = -1 and n
  // are the NaNs (every comparison with them is false).
  std::vector<double> breaks_;
  const double* breakPoints() const { return breaks_.data() + 1; }
  std::vector<Interval> intervals_;   // n + 1 intervals, index k + 1
  int tableSize_ = 0;
  std::vector<float> table_;  // Psi over (gamma_a, gamma_b), row-major in gamma_b
};

// Bilinear lookup at gamma = x / (1 + x) for both arguments, with one division:
// a / (1 + a) = a (1 + b) / ((1 + a)(1 + b)). Arguments are clamped to 1e150 so that the
// product cannot overflow; gamma is 1 in double from 2^53 on anyway.
[[gnu::always_inline]] inline double Integrator::psiTable(double a, double b) const {
  const int n = tableSize_;
  a = std::min(a, 1e150), b = std::min(b, 1e150);
  const double a1 = 1.0 + a, b1 = 1.0 + b, scale = (n - 1) / (a1 * b1);
  const double ga = a * b1 * scale, gb = b * a1 * scale;
  const int ia = std::min(int(ga), n - 2), ib = std::min(int(gb), n - 2);
  const double fa = ga - ia, fb = gb - ib;
  const float* row0 = &table_[std::size_t(ib) * n + ia];
  const float* row1 = row0 + n;
  return (1 - fb) * ((1 - fa) * row0[0] + fa * row0[1]) + fb * ((1 - fa) * row1[0] + fa * row1[1]);
}

[[gnu::always_inline]] inline PieceResult Integrator::piece(double D, const TfSample& f, const TfSample& b) const {
  const double ta = f.tau * D, tb = b.tau * D;
  double alpha, wf, wb;
  // The table integrators first, tested on the table's size (which the lookup loads anyway):
  // they are the tables' and the benchmarks' integrators, and this is one compare a piece.
  if (tableSize_ != 0) {
    // The tables' error (>= 1.15e-5) dwarfs that of 1 - exp(x) against -expm1(x), which is
    // at most 1.2e-16 absolute (measured in integrator_test.cpp): exp is the cheaper function,
    // and inline (fast_exp.h, within 1 ULP of std::exp) it is no call.
    const double zeta = expNonPositive(-0.5 * (ta + tb));
    const double ps = psiTable(ta, tb);
    alpha = 1.0 - zeta;
    wf = 1.0 - ps;
    wb = ps - zeta;
  } else if (kind_ == IntegratorKind::Exact) {
    // Thin pieces (nearly all of them): alpha = 1 - zeta is the sum of the two weights, both
    // positive, so it keeps their relative accuracy without an expm1 call.
    WeightPair w;
    if (ta + tb < kSeriesDepth) {
      w = seriesWeights(ta, 0.5 * (tb - ta));
      alpha = w[0] + w[1];
    } else {
      alpha = -std::expm1(-0.5 * (ta + tb));
      w = closedFormWeights(ta, tb, 1.0 - alpha);
    }
    wf = w[0], wb = w[1];
  } else {  // Average, Midpoint
    alpha = -std::expm1(-D * 0.5 * (f.tau + b.tau));
    return {0.5 * (f.r + b.r) * alpha, 0.5 * (f.g + b.g) * alpha, 0.5 * (f.b + b.b) * alpha, alpha};
  }
  return {f.r * wf + b.r * wb, f.g * wf + b.g * wb, f.b * wf + b.b * wb, alpha};
}

template <class Count>
int Integrator::segment(double D, double sf, double sb, Rgba& px, SegmentCarry& carry, Count& count) const {
  if (!(D > 0)) return 0;
  if (kind_ == IntegratorKind::Midpoint) {
    const double sm = 0.5 * (sf + sb);
    const TfSample m = sampleIn(locate(sm, count), sm);
    compositePiece(D, m, m, px);
    return 1;
  }
  int kf;
  TfSample f;
  if (sf == carry.s) {
    kf = carry.k;
    f = carry.sample;
  } else {
    kf = locate(sf, count);
    f = sampleIn(kf, sf);
  }
  const int kb = locateFrom(kf, sb, count);
  const TfSample back = sampleIn(kb, sb);
  carry = {sb, kb, back};
  if (kf == kb) {
    compositePiece(D, f, back, px);
    return 1;
  }
  // Split at every control point strictly between sf and sb, in the ray's order: indices
  // kf+1..kb when the scalar rises, kf down to kb+1 when it falls.
  const bool rising = sf < sb;
  const double lo = rising ? sf : sb, hi = rising ? sb : sf, inv = 1.0 / (sb - sf);
  const int step = rising ? 1 : -1;
  double t0 = 0.0;
  int pieces = 0;
  for (int k = rising ? kf + 1 : kf; rising ? k <= kb : k > kb; k += step) {
    count();
    const double sk = breakPoints()[k];
    if (!(lo < sk && sk < hi)) continue;
    const double t1 = (sk - sf) * inv;
    const TfSample b = controlPoint(k);
    compositePiece(D * (t1 - t0), f, b, px);
    ++pieces;
    f = b;
    t0 = t1;
  }
  compositePiece(D * (1.0 - t0), f, back, px);
  return pieces + 1;
}

}  // namespace umvr
