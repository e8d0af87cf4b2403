// The shared integrator alone (issue 11): Integrator/<kind>/<stream> composites a fixed
// stream of rays (consecutive segments sharing their scalars, as in a cell walk) through the
// Blunt Fin's transfer function (datasets/tf/blunt.tf when present, else the default preset
// over its range). Streams: `thin`, segments like a Blunt Fin frame's (optical depth of a
// piece mostly below 0.05, about one piece per segment), and `thick`, optical depths up to
// about 10, where `exact` takes its closed forms. Counters: CPU ns per segment and pieces
// per segment. Under callgrind, `integrateStream` is the function to collect: its
// instructions divided by the segments of all its calls (10,000 a call) are what
//   valgrind --tool=callgrind --toggle-collect='*integrateStream*' build/bin/umvr-bench
//   --benchmark_filter=Integrator/exact/thin --benchmark_min_time=0.01
// counts per segment.
#include "integrator_bench.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "../../algorithms/common/integrator.h"
#include "../timed_frame.h"

namespace umvr {
namespace {

struct BenchSegment {
  double length, sFront, sBack;
};

// Rays of 100 segments whose scalar walks by small steps (a few cross a control point), the
// scalar range and lengths chosen so that the Blunt Fin's taus give the stream's depths.
std::vector<BenchSegment> makeStream(double sLo, double sHi, double maxLength, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.01 * (sHi - sLo));
  std::uniform_real_distribution<double> start(sLo, sHi), length(0.0, maxLength);
  std::vector<BenchSegment> out;
  for (int ray = 0; ray < 100; ++ray) {
    double s = start(rng);
    for (int k = 0; k < 100; ++k) {
      double next = s + step(rng);
      if (next < sLo || next > sHi) next = s - (next - s);
      out.push_back({length(rng), s, next});
      s = next;
    }
  }
  return out;
}

// Not inlined, so that callgrind can collect it alone; the segment calls inside are the ones
// every renderer inlines.
[[gnu::noinline]] int integrateStream(const Integrator& integrator, const std::vector<BenchSegment>& stream,
                                      Rgba& sum) {
  int pieces = 0;
  for (std::size_t i = 0; i < stream.size(); i += 100) {
    Rgba px;
    SegmentCarry carry;
    for (std::size_t k = i; k < i + 100; ++k)
      pieces += integrator.segment(stream[k].length, stream[k].sFront, stream[k].sBack, px, carry);
    sum.r += px.r, sum.g += px.g, sum.b += px.b, sum.a += px.a;
  }
  return pieces;
}

void integratorBench(benchmark::State& state, IntegratorKind kind, double maxLength) {
  const std::string tfPath = "datasets/tf/blunt.tf";
  const double sLo = 0.19, sHi = 4.98;  // the Blunt Fin's density range
  const TransferFunction tf = std::filesystem::exists(tfPath) ? TransferFunction::load(tfPath)
                                                                : TransferFunction::preset("default", sLo, sHi, 1.0);
  const Integrator integrator(kind, tf);
  const std::vector<BenchSegment> stream = makeStream(sLo, sHi, maxLength, 42);
  Rgba sum;
  int pieces = 0;
  double cpuSeconds = 0;
  for (auto _ : state) {
    const double cpu0 = processCpuSeconds();
    pieces = integrateStream(integrator, stream, sum);
    cpuSeconds += processCpuSeconds() - cpu0;
    benchmark::DoNotOptimize(sum);
  }
  const double segments = double(stream.size()), frames = double(state.iterations());
  state.counters["segments"] = segments;
  state.counters["pieces_per_segment"] = double(pieces) / segments;
  state.counters["cpu_ns_per_segment"] = 1e9 * cpuSeconds / (frames * segments);
}

}  // namespace

void registerIntegratorBenchmarks() {
  // thin: lengths up to 0.01 (tau <= 4: piece depths below 0.04); thick: up to 2.5.
  for (const auto& [stream, maxLength] : {std::pair{"thin", 0.01}, std::pair{"thick", 2.5}})
    for (IntegratorKind kind : {IntegratorKind::Exact, IntegratorKind::Psi1024, IntegratorKind::Psi512,
                                IntegratorKind::Average, IntegratorKind::Midpoint})
      benchmark::RegisterBenchmark(
          (std::string("Integrator/") + integratorName(kind) + "/" + stream).c_str(),
          [kind, maxLength = maxLength](benchmark::State& s) { integratorBench(s, kind, maxLength); })
          ->Unit(benchmark::kMicrosecond);
}

}  // namespace umvr
