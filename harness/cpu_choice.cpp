#include "cpu_choice.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

namespace umvr {

std::vector<int> allowedCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int k = 0; k < CPU_SETSIZE; ++k)
    if (CPU_ISSET(k, &set)) cpus.push_back(k);
  return cpus;
}

namespace {

// Follow `steps` links of `next` from slot `k` with a dependent multiply-add beside them; `k`
// is left at the slot reached. The result is returned so that the work cannot be dropped.
double probeOnce(const std::vector<std::uint32_t>& next, int steps, std::uint32_t& k) {
  const auto t0 = std::chrono::steady_clock::now();
  double x = 1.0;
  for (int step = 0; step < steps; ++step) {
    k = next[k];
    x = x * 0.9999999 + double(k & 7);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return seconds + (x < 0 ? 1e-300 * double(k) : 0.0);
}

// The cache probe: a random cycle through 2 MiB of 32-bit indices, 2^20 steps.
constexpr std::size_t kCacheSlots = std::size_t(1) << 19;
constexpr int kCacheSteps = 1 << 20;
// The memory probe: one 4-byte slot per 64-byte line of 64 MiB, 2^17 steps a try, each try
// going on where the last stopped: two CPUs' four tries read every line once, and a line is
// read again only after 64 MiB of others, so no try finds its lines in a cache.
constexpr std::size_t kMemorySlots = std::size_t(1) << 24, kMemoryStride = 16;
constexpr int kMemorySteps = 1 << 17;

// The throughput probe: independent one-cycle integer chains and a branch taken by a fixed
// 64-bit pattern, which the predictor learns, so that nothing waits on a latency and the loop
// runs as fast as the core issues. The empty asm in one arm keeps the branch a branch (no
// conditional move) and the loop scalar.
constexpr int kThroughputSteps = 1 << 25;

volatile std::uint64_t throughputSink;  // keeps the loop's result, so that it is computed

double throughputOnce(std::uint64_t& state) {
  constexpr std::uint64_t kPattern = 0xb5c3a7e1d2f49867ull;
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t a = state, b = ~state, d = 7, e = 11;
  for (int i = 0; i < kThroughputSteps; ++i) {
    const std::uint64_t u = std::uint64_t(i);
    a += u;
    b ^= u + 1;
    if ((kPattern >> (u & 63)) & 1) {
      d += a;
      asm volatile("" : "+r"(d));
    } else {
      e ^= b;
    }
  }
  state = a ^ b ^ d ^ e;
  throughputSink = state;  // before the clock stops: a volatile store is not moved past the call
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool pinTo(int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return sched_setaffinity(0, sizeof one, &one) == 0;
}

}  // namespace

// Sattolo's shuffle with a fixed LCG (the same probe on every CPU and every run) of the
// stride-th slots: one cycle through all of them. With stride 1 and 2^19 slots this is the
// cache probe's cycle of every earlier result, so their times stay comparable.
std::vector<std::uint32_t> strideCycle(std::size_t slots, std::size_t stride) {
  const std::size_t n = slots / stride;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  for (std::size_t i = n - 1; i > 0; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const std::size_t j = std::size_t(state >> 33) % i;
    std::swap(order[i], order[j]);
  }
  if (stride == 1) return order;
  std::vector<std::uint32_t> next(slots, 0u);
  for (std::size_t k = 0; k < n; ++k) next[k * stride] = std::uint32_t(order[k] * stride);
  return next;
}

std::vector<double> probeCpus(const std::vector<int>& cpus, int tries, ProbeKind kind) {
  const bool memory = kind == ProbeKind::Memory;
  // Built for this call and freed at its end: a matrix forks a cell's child after the probes,
  // and the child's peak RSS counts whatever the parent holds resident then (harness/
  // matrix_test.cpp, ChildPeakRssIsNotWhatTheParentHeld).
  const std::vector<std::uint32_t> next = kind == ProbeKind::Cache    ? strideCycle(kCacheSlots, 1)
                                          : kind == ProbeKind::Memory ? strideCycle(kMemorySlots, kMemoryStride)
                                                                      : std::vector<std::uint32_t>();
  const int steps = memory ? kMemorySteps : kCacheSteps;
  std::uint32_t k = 0;
  std::uint64_t state = 1;
  // The cache probe reads the same 2 MiB every try (from slot 0, as it always has); the memory
  // probe never comes back to a line soon.
  auto once = [&] {
    if (kind == ProbeKind::Throughput) return throughputOnce(state);
    if (!memory) k = 0;
    return probeOnce(next, steps, k);
  };
  cpu_set_t saved;
  CPU_ZERO(&saved);
  const bool restore = sched_getaffinity(0, sizeof saved, &saved) == 0;
  std::vector<double> seconds;
  for (const int cpu : cpus) {
    if (!pinTo(cpu)) {
      seconds.push_back(-1);
      continue;
    }
    double best = once();  // also brings the cache probe's buffer into this CPU's caches
    for (int t = 0; t < tries; ++t) best = std::min(best, once());
    seconds.push_back(best);
  }
  if (restore) sched_setaffinity(0, sizeof saved, &saved);
  return seconds;
}

std::vector<double> probeCpusTogether(const std::vector<int>& cpus, int tries) {
  std::vector<double> seconds(cpus.size(), -1.0);
  std::atomic<int> ready{0}, finished{0};
  const int n = int(cpus.size());
  std::vector<std::thread> threads;
  for (int k = 0; k < n; ++k) {
    threads.emplace_back([&, k] {
      const bool pinned = pinTo(cpus[std::size_t(k)]);
      const std::vector<std::uint32_t> next = strideCycle(kCacheSlots, 1);  // each its own, as threads' are
      ready.fetch_add(1);
      while (ready.load() < n) std::this_thread::yield();
      if (!pinned) {
        finished.fetch_add(1);
        return;
      }
      // Keep probing until every thread has its tries, and count a probe only when no thread
      // had stopped by its end: each counted probe ran while all the others were running too.
      std::uint32_t slot = 0;
      probeOnce(next, kCacheSteps, slot);  // warm-up: brings the buffer into this CPU's caches
      double best = -1.0;
      for (int t = 0; finished.load() < n; ++t) {
        slot = 0;
        const double s = probeOnce(next, kCacheSteps, slot);
        if (finished.load() < n) best = best < 0 ? s : std::min(best, s);
        if (t + 1 == tries) finished.fetch_add(1);
      }
      seconds[std::size_t(k)] = best;
    });
  }
  for (std::thread& t : threads) t.join();
  return seconds;
}

double parallelCeiling(const std::vector<double>& alone, const std::vector<double>& together) {
  const int best = fastest(alone);
  if (best < 0) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < together.size(); ++k)
    if (together[k] > 0) sum += alone[std::size_t(best)] / together[k];
  return sum;
}

int fastest(const std::vector<double>& seconds) {
  int best = -1;
  for (int k = 0; k < int(seconds.size()); ++k)
    if (seconds[std::size_t(k)] >= 0 && (best < 0 || seconds[std::size_t(k)] < seconds[std::size_t(best)])) best = k;
  return best;
}

}  // namespace umvr
