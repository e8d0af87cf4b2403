#include "integrator.h"

#include <gtest/gtest.h>

#include "error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace umvr {
namespace {

// Adaptive Gauss–Kronrod (7/15) quadrature in long double: the independent check of the
// closed forms.
long double gk15(const std::function<long double(long double)>& f, long double a, long double b, long double& err) {
  static const long double xk[8] = {0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
                                    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
                                    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
                                    0.207784955007898467600689403773245L, 0.0L};
  static const long double wk[8] = {0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
                                    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
                                    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
                                    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  static const long double wg[4] = {0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
                                    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
  const long double c = (a + b) / 2, h = (b - a) / 2;
  long double k = wk[7] * f(c), g = wg[3] * f(c);
  for (int i = 0; i < 7; ++i) {
    const long double f1 = f(c - h * xk[i]), f2 = f(c + h * xk[i]);
    k += wk[i] * (f1 + f2);
    if (i % 2 == 1) g += wg[i / 2] * (f1 + f2);
  }
  err = std::fabs((k - g) * h);
  return k * h;
}

long double integrate(const std::function<long double(long double)>& f, long double a, long double b, long double tol,
                      int depth = 0, int maxDepth = 40) {
  long double err;
  const long double whole = gk15(f, a, b, err);
  if (err <= tol || depth > maxDepth) return whole;
  const long double m = (a + b) / 2;
  return integrate(f, a, m, tol / 2, depth + 1, maxDepth) + integrate(f, m, b, tol / 2, depth + 1, maxDepth);
}

long double psiQuadrature(long double a, long double b) {
  auto f = [=](long double u) { return std::exp(-a * u - (b - a) * u * u / 2); };
  const long double approx = integrate(f, 0, 1, 1e-6L);
  return integrate(f, 0, 1, std::fabs(approx) * 1e-16L);
}

double logUniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

TEST(Psi, ClosedFormMatchesQuadratureOverOpticalDepths) {
  std::mt19937_64 rng(12345);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    double a = logUniform(rng, 1e-9, 1e3), b = logUniform(rng, 1e-9, 1e3);
    if (n % 7 == 0) b = a * (1 + logUniform(rng, 1e-12, 1e-2));  // nearly constant tau
    if (n % 11 == 0) a = 0;
    const double exact = psiExact(a, b);
    const long double q = psiQuadrature(a, b);
    const double rel = double(std::fabs(exact - q) / q);
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 1e-12) << "a=" << a << " b=" << b << " psi=" << exact << " quadrature=" << double(q);
  }
  RecordProperty("worstRelativeError", std::to_string(worst));
  std::printf("psiExact worst relative error over 3000 segments: %.3g\n", worst);
}

TEST(Psi, SpecialValues) {
  EXPECT_DOUBLE_EQ(psiExact(0, 0), 1.0);
  EXPECT_NEAR(psiExact(2, 2), (1 - std::exp(-2.0)) / 2, 1e-15);
  EXPECT_GT(psiExact(1e3, 1e3), 0.0);
}

// The colour of one linear piece against quadrature of ∫ tau c T over the piece.
TEST(Integrator, ExactPieceMatchesQuadrature) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> col(0, 1);
  const Integrator integ(IntegratorKind::Exact, TransferFunction({{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}));
  for (int n = 0; n < 2000; ++n) {
    const double D = 1.0;
    const TfSample f{col(rng), col(rng), col(rng), logUniform(rng, 1e-9, 1e3)};
    const TfSample b{col(rng), col(rng), col(rng), logUniform(rng, 1e-9, 1e3)};
    const PieceResult p = integ.piece(D, f, b);
    auto tau = [&](long double u) { return f.tau + (b.tau - f.tau) * u; };
    auto T = [&](long double u) { return std::exp(-(f.tau * u + (b.tau - f.tau) * u * u / 2) * D); };
    auto colourAt = [&](long double u) { return f.r + (b.r - f.r) * u; };
    auto integrand = [&](long double u) { return D * tau(u) * colourAt(u) * T(u); };
    const long double approx = integrate(integrand, 0, 1, 1e-6L);
    const long double q = integrate(integrand, 0, 1, std::fabs(approx) * 1e-16L + 1e-300L);
    ASSERT_LE(std::fabs(p.r - q), 1e-9 * std::fabs(q) + 1e-18) << "tau_f=" << f.tau << " tau_b=" << b.tau;
    const long double alpha = -std::expm1((long double)(-(f.tau + b.tau) / 2 * D));
    ASSERT_LE(std::fabs(p.alpha - alpha), 1e-12 * alpha + 1e-300);
  }
}

// The two colour weights themselves, 1 - Psi and Psi - zeta, against quadrature of integrands
// that do not cancel (-expm1(-q) and zeta expm1(q(1) - q)): thin pieces are nearly all of a
// frame's, and there Psi's own relative error (Psi near 1) says nothing about the weights.
// Depths from 1e-12 to 1e3, crowded on both sides of the series' limit a + b = kSeriesDepth.
TEST(Integrator, ExactWeightsMatchQuadrature) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> share(0, 1), near(0.9, 1.1);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    double a, b;
    if (n % 3 == 0) {  // a + b within 10 % of the series' limit, any split
      const double sum = kSeriesDepth * near(rng), x = share(rng);
      a = sum * x, b = sum * (1 - x);
    } else {
      a = logUniform(rng, 1e-12, 1e3), b = logUniform(rng, 1e-12, 1e3);
    }
    if (n % 7 == 0) b = a;  // constant tau
    if (n % 11 == 0) a = 0;
    const long double la = a, lb = b, zeta = std::exp(-(la + lb) / 2);
    auto q = [=](long double u) { return la * u + (lb - la) * u * u / 2; };
    auto front = [=](long double u) { return -std::expm1(-q(u)); };
    auto back = [=](long double u) { return zeta * std::expm1(q(1) - q(u)); };
    long double wf = integrate(front, 0, 1, 1e-6L), wb = integrate(back, 0, 1, 1e-6L);
    wf = integrate(front, 0, 1, wf * 1e-16L, 0, 16), wb = integrate(back, 0, 1, wb * 1e-16L, 0, 16);
    const WeightPair w = a + b < kSeriesDepth ? seriesWeights(a, (b - a) / 2) : closedFormWeights(a, b, double(zeta));
    const double rel = double(std::max(std::fabs(w[0] - wf) / wf, std::fabs(w[1] - wb) / wb));
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 1e-10) << "a=" << a << " b=" << b << " weights " << w[0] << ", " << w[1];
  }
  std::printf("exact weights: worst relative error over 3000 pieces %.3g\n", worst);
}

// Whole segments through hard transfer functions, composited, against an independent
// reference: the test splits each segment at the control points itself and integrates each
// piece's colour by quadrature in long double. Steep ramps (tau from 0 to 1e3 within 1e-6 of
// the scalar), jumps (two points at one scalar), 500 random points, and zero-length
// segments (which must change nothing).
struct ReferencePixel {
  long double r = 0, g = 0, b = 0, a = 0;
};

void referenceSegment(const std::vector<TfPoint>& P, double D, double sf, double sb, ReferencePixel& px) {
  if (!(D > 0)) return;
  // Ray parameters t in [0, 1] where the scalar crosses a control point, in ray order.
  std::vector<long double> cuts = {0.0L};
  for (const TfPoint& p : P)
    if (std::min(sf, sb) < p.s && p.s < std::max(sf, sb)) cuts.push_back((p.s - (long double)sf) / (sb - sf));
  cuts.push_back(1.0L);
  std::sort(cuts.begin(), cuts.end());
  auto value = [&](long double s) {  // the function on the open interval around s
    if (s <= P.front().s) return P.front();
    if (s >= P.back().s) return P.back();
    std::size_t k = 0;
    while (P[k + 1].s <= s) ++k;
    const TfPoint &lo = P[k], &hi = P[k + 1];
    const long double w = (s - lo.s) / (hi.s - lo.s);
    return TfPoint{double(s), double(lo.r + w * (hi.r - lo.r)), double(lo.g + w * (hi.g - lo.g)),
                   double(lo.b + w * (hi.b - lo.b)), double(lo.tau + w * (hi.tau - lo.tau))};
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const long double L = D * (cuts[i + 1] - cuts[i]);
    if (!(L > 0)) continue;
    // The piece's end values are the limits from inside it: evaluate just inside each end
    // of the interval that holds its midpoint, by linearity from two interior samples.
    const long double t0 = cuts[i], t1 = cuts[i + 1];
    auto s = [&](long double t) { return sf + (sb - (long double)sf) * t; };
    const TfPoint m0 = value(s(t0 + (t1 - t0) / 4)), m1 = value(s(t0 + 3 * (t1 - t0) / 4));
    auto at = [&](double TfPoint::*field, long double u) {  // u in [0, 1] along the piece
      return m0.*field + (m1.*field - m0.*field) * (u - 0.25L) * 2;
    };
    auto optical = [&](long double u) {  // ∫₀ᵘ tau
      const long double tf = at(&TfPoint::tau, 0), tb = at(&TfPoint::tau, 1);
      return L * (tf * u + (tb - tf) * u * u / 2);
    };
    const long double alpha = -std::expm1(-optical(1));
    long double colour[3];
    double TfPoint::*fields[3] = {&TfPoint::r, &TfPoint::g, &TfPoint::b};
    for (int c = 0; c < 3; ++c) {
      auto f = [&](long double u) { return L * at(&TfPoint::tau, u) * at(fields[c], u) * std::exp(-optical(u)); };
      const long double approx = integrate(f, 0, 1, 1e-6L);
      colour[c] = integrate(f, 0, 1, std::fabs(approx) * 1e-15L + 1e-300L, 0, 20);
    }
    const long double t = 1 - px.a;
    px.r += t * colour[0], px.g += t * colour[1], px.b += t * colour[2], px.a += t * alpha;
  }
}

TEST(Integrator, ExactSegmentsMatchQuadratureOnHardTransferFunctions) {
  std::vector<std::vector<TfPoint>> functions = {
      // a steep ramp: tau 0 -> 1e3 between 0.5 and 0.5 + 1e-6
      {{0, 0.2, 0.4, 0.9, 0}, {0.5, 0.2, 0.4, 0.9, 0}, {0.500001, 1, 0.3, 0.1, 1000}, {1, 0.9, 0.9, 0.1, 1000}},
      // jumps: two points at one scalar, a thin opaque shell
      {{0, 1, 0, 0, 0.1}, {0.3, 1, 0, 0, 0.1}, {0.3, 0, 1, 0, 50}, {0.31, 0, 1, 0, 50}, {0.31, 0, 0, 1, 0.01},
       {1, 0, 0, 1, 0.01}},
  };
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<TfPoint> many;  // 500 random points
  for (int i = 0; i < 500; ++i) many.push_back({u(rng), u(rng), u(rng), u(rng), logUniform(rng, 1e-6, 200)});
  std::sort(many.begin(), many.end(), [](const TfPoint& x, const TfPoint& y) { return x.s < y.s; });
  functions.push_back(many);
  std::uniform_real_distribution<double> scalar(-0.1, 1.1), move(-0.02, 0.02);
  double worst = 0;
  for (const auto& points : functions) {
    const Integrator integ(IntegratorKind::Exact, TransferFunction(points));
    for (int ray = 0; ray < 40; ++ray) {
      Rgba px;
      SegmentCarry carry;
      ReferencePixel ref;
      double s = scalar(rng);
      for (int step = 0; step < 30; ++step) {
        const double next = step % 5 == 0 ? scalar(rng) : s + move(rng);
        // Lengths from 1e-9 to 1: optical depths from 1e-15 to 1e3; every 7th zero.
        const double D = step % 7 == 0 ? 0.0 : logUniform(rng, 1e-9, 1.0);
        const Rgba before = px;
        integ.segment(D, s, next, px, carry);
        referenceSegment(points, D, s, next, ref);
        if (D == 0) {
          ASSERT_EQ(px.r, before.r);
          ASSERT_EQ(px.a, before.a);
        }
        s = next;
      }
      const double err[4] = {double(std::fabs(px.r - ref.r) / (ref.r + 1e-300L)),
                             double(std::fabs(px.g - ref.g) / (ref.g + 1e-300L)),
                             double(std::fabs(px.b - ref.b) / (ref.b + 1e-300L)),
                             double(std::fabs(px.a - ref.a) / (ref.a + 1e-300L))};
      for (double e : err) worst = std::max(worst, e);
      ASSERT_LE(*std::max_element(err, err + 4), 1e-9) << "function " << &points - &functions[0] << " ray " << ray;
    }
  }
  std::printf("exact segments on hard transfer functions: worst relative error %.3g\n", worst);
}

// The bounds written in integrator.h, re-measured: max abs error of a piece's colour and
// alpha against `exact` over random pieces with D·tau in [0, 50].
double measuredMaxError(IntegratorKind kind) {
  const TransferFunction tf({{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}});
  const Integrator ref(IntegratorKind::Exact, tf), integ(kind, tf);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> col(0, 1), depth(0, 50);
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    const TfSample f{col(rng), col(rng), col(rng), depth(rng)};
    const TfSample b{col(rng), col(rng), col(rng), depth(rng)};
    const PieceResult x = ref.piece(1.0, f, b), y = integ.piece(1.0, f, b);
    worst = std::max({worst, std::fabs(x.r - y.r), std::fabs(x.g - y.g), std::fabs(x.b - y.b), std::fabs(x.alpha - y.alpha)});
  }
  std::printf("%s: max abs piece error %.3g\n", integratorName(kind), worst);
  return worst;
}

TEST(Integrator, TableIntegratorsWithinDocumentedBounds) {
  EXPECT_LE(measuredMaxError(IntegratorKind::Psi1024), 1.2e-5);
  EXPECT_LE(measuredMaxError(IntegratorKind::Psi512), 5e-5);
  EXPECT_LE(measuredMaxError(IntegratorKind::Average), 0.48);
}

TEST(Integrator, MidpointWithinDocumentedBound) {
  // Midpoint samples the segment once, without splitting at control points: measure it on
  // whole segments through a transfer function with an interior peak.
  const TransferFunction tf({{0, 0, 0, 0, 0}, {0.5, 1, 0.5, 0.2, 30}, {1, 0, 0, 1, 0}});
  const Integrator ref(IntegratorKind::Exact, tf), mid(IntegratorKind::Midpoint, tf);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> s(0, 1), len(0, 1);
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    Rgba a, b;
    const double D = len(rng), s0 = s(rng), s1 = s(rng);
    ref.segment(D, s0, s1, a);
    mid.segment(D, s0, s1, b);
    worst = std::max({worst, std::fabs(a.r - b.r), std::fabs(a.a - b.a)});
  }
  std::printf("midpoint: max abs segment error %.3g\n", worst);
  EXPECT_LE(worst, 0.67);
  EXPECT_GT(worst, 1e-3);  // it really is the cheap, inexact baseline
}

TEST(Integrator, SplitsAtControlPointsInRayOrder) {
  // A step in tau at s = 0.5: the segment from 0 to 1 is half clear, half opaque-ish.
  const TransferFunction tf({{0, 1, 0, 0, 0}, {0.5, 1, 0, 0, 0}, {0.5, 0, 0, 1, 2}, {1, 0, 0, 1, 2}});
  const Integrator integ(IntegratorKind::Exact, tf);
  Rgba fwd, back;
  EXPECT_EQ(integ.segment(1.0, 0.0, 1.0, fwd), 3);
  integ.segment(1.0, 1.0, 0.0, back);
  const double alpha = 1 - std::exp(-2 * 0.5);
  EXPECT_NEAR(fwd.a, alpha, 1e-14);
  EXPECT_NEAR(back.a, alpha, 1e-14);
  EXPECT_NEAR(fwd.b, alpha, 1e-14);  // blue emitted only where tau > 0
  EXPECT_NEAR(fwd.r, 0.0, 1e-14);
}

// A ray's carry (the back sample of its last segment) changes nothing: the same colour, bit
// for bit, and the same piece counts as sampling both ends of every segment afresh, for
// rising, falling and jumping scalars, repeated and coincident control points included. For
// the table integrators this also holds the one-piece fast path of segment() (a carried
// front, the back in its interval) to the general path, which the fresh segments take.
TEST(Integrator, CarryGivesTheSameSegments) {
  const TransferFunction tf({{0, 1, 0, 0, 0.5}, {0.2, 0.5, 0.5, 0, 3}, {0.5, 0, 1, 0, 0}, {0.5, 0, 0, 1, 2},
                             {0.7, 1, 1, 0, 8}, {0.9, 0.2, 0.2, 0.2, 1}, {1, 0, 0, 1, 4}});
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-0.2, 1.2), len(0, 0.3);
  for (IntegratorKind kind : {IntegratorKind::Exact, IntegratorKind::Psi1024, IntegratorKind::Average}) {
    const Integrator integ(kind, tf);
    for (int ray = 0; ray < 500; ++ray) {
      Rgba carried, fresh;
      SegmentCarry carry;
      double s = u(rng);
      for (int step = 0; step < 40; ++step) {
        // Mostly small moves, sometimes a jump across several control points, sometimes a
        // control point itself, sometimes a segment that does not start where the last ended.
        double next = step % 9 == 0 ? u(rng) : s + 0.05 * (u(rng) - 0.5);
        if (step % 13 == 0) next = 0.5;
        const double front = step % 17 == 0 ? u(rng) : s;
        const double D = step % 11 == 0 ? 0.0 : len(rng);
        ASSERT_EQ(integ.segment(D, front, next, carried, carry), integ.segment(D, front, next, fresh));
        ASSERT_EQ(carried.r, fresh.r);
        ASSERT_EQ(carried.g, fresh.g);
        ASSERT_EQ(carried.b, fresh.b);
        ASSERT_EQ(carried.a, fresh.a);
        s = next;
      }
    }
  }
}

// A segment's work is bounded by the control points inside it (and a binary search when it
// does not start at the carried scalar), not by the transfer function's 200,001 points: a
// scan of the whole function on each segment made every renderer crawl.
TEST(Integrator, SegmentWorkIsBoundedByTheControlPointsCrossed) {
  const int n = 200001;
  std::vector<TfPoint> points;
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / (n - 1);
    points.push_back({s, s, 1 - s, 0.5, 2 * s});
  }
  const Integrator integ(IntegratorKind::Exact, TransferFunction(points));
  const auto& breaks = integ.transferFunction().points();
  auto inside = [&](double a, double b) {
    return std::size_t(std::count_if(breaks.begin(), breaks.end(), [&](const TfPoint& p) {
      return std::min(a, b) < p.s && p.s < std::max(a, b);
    }));
  };
  const std::size_t search = 2 * std::size_t(std::ceil(std::log2(double(n)))) + 2;
  SegmentCarry carry;
  Rgba px;
  // Rising, falling, a jump (stale carry), beyond both ends, and a long segment.
  const std::vector<std::pair<double, double>> segments = {
      {0.3, 0.300017}, {0.300017, 0.29999}, {0.71, 0.7100001}, {0.7100001, 0.70998}, {1.2, 1.5}, {-0.4, -0.1},
      {-0.1, 0.02}};
  for (const auto& [sf, sb] : segments) {
    const bool carried = sf == carry.s;
    WorkCount work;
    const int pieces = integ.segment(0.1, sf, sb, px, carry, work);
    const std::size_t crossed = inside(sf, sb);
    EXPECT_EQ(std::size_t(pieces), crossed + 1) << sf << " -> " << sb;
    EXPECT_LE(work.steps, 2 * crossed + 2 + (carried ? 0 : search)) << sf << " -> " << sb;
  }
}

// Splitting at collinear control points changes a ray's colour only by rounding: rays through
// 200,001 points sampled from a 3-point function (its kink among them) against the function.
TEST(Integrator, ManyCollinearPointsGiveTheSmallFunctionsColour) {
  const TransferFunction small({{0, 0.2, 0.8, 0.5, 0.4}, {0.5, 1, 0.3, 0.1, 8}, {1, 0.1, 0.1, 0.9, 2}});
  std::vector<TfPoint> points;
  for (int i = 0; i < 200001; ++i) {
    const double s = i / 200000.0;
    const TfSample v = small(s);
    points.push_back({s, v.r, v.g, v.b, v.tau});
  }
  const Integrator a(IntegratorKind::Exact, small), b(IntegratorKind::Exact, TransferFunction(points));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.1, 1.1), len(0, 0.05);
  double worst = 0;
  for (int ray = 0; ray < 20; ++ray) {
    Rgba pa, pb;
    SegmentCarry ca, cb;
    double s = u(rng);
    for (int step = 0; step < 40; ++step) {
      const double next = s + 0.1 * (u(rng) - 0.5), D = len(rng);
      a.segment(D, s, next, pa, ca);
      b.segment(D, s, next, pb, cb);
      s = next;
    }
    worst = std::max({worst, std::fabs(pa.r - pb.r), std::fabs(pa.g - pb.g), std::fabs(pa.b - pb.b),
                      std::fabs(pa.a - pb.a)});
    EXPECT_GT(pa.a, 0.05);
  }
  std::printf("200,001 collinear points: max abs colour difference %.3g\n", worst);
  EXPECT_LE(worst, 1e-12);
}

// The table integrators take alpha as 1 - exp(-x) (exp is cheaper than expm1); measured
// here: its absolute error against exact's -expm1(-x) stays at the rounding of 1 - zeta.
TEST(Integrator, TableAlphaWithinRoundingOfExpm1) {
  const TransferFunction tf({{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}});
  const Integrator ref(IntegratorKind::Exact, tf), table(IntegratorKind::Psi1024, tf);
  std::mt19937_64 rng(3);
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    const TfSample f{0.5, 0.5, 0.5, logUniform(rng, 1e-12, 60)}, b{0.5, 0.5, 0.5, logUniform(rng, 1e-12, 60)};
    worst = std::max(worst, std::fabs(ref.piece(1.0, f, b).alpha - table.piece(1.0, f, b).alpha));
  }
  std::printf("psi1024 alpha: max abs error against -expm1 %.3g\n", worst);
  EXPECT_LE(worst, 1.2e-16);
}

TEST(Integrator, CompositingIsFrontToBack) {
  const TransferFunction tf({{0, 1, 0, 0, 1}, {1, 0, 0, 1, 1}});
  const Integrator integ(IntegratorKind::Exact, tf);
  Rgba px;
  integ.segment(1.0, 0.0, 0.0, px);  // red in front
  integ.segment(1.0, 1.0, 1.0, px);  // blue behind
  const double a1 = 1 - std::exp(-1.0);
  EXPECT_NEAR(px.r, a1, 1e-14);
  EXPECT_NEAR(px.b, (1 - a1) * a1, 1e-14);
  EXPECT_NEAR(px.a, 1 - std::exp(-2.0), 1e-14);
}

TEST(Integrator, EarlyTermination) {
  const TransferFunction tf({{0, 1, 1, 1, 100}, {1, 1, 1, 1, 100}});
  EXPECT_FALSE(Integrator(IntegratorKind::Exact, tf).done(Rgba{1, 1, 1, 0.9999}));
  EXPECT_TRUE(Integrator(IntegratorKind::Exact, tf, true).done(Rgba{1, 1, 1, 0.9999}));
}

TEST(Integrator, UnknownNameRejected) { EXPECT_THROW(parseIntegrator("simpson"), InputError); }

}  // namespace
}  // namespace umvr
