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

// A random cycle through 2 MiB of 32-bit indices (L2 and L3 traffic, as a renderer's cell
// walk makes) with a dependent multiply-add beside it. The result is returned so that the
// work cannot be dropped.
double probeOnce(const std::vector<std::uint32_t>& next) {
  const auto t0 = std::chrono::steady_clock::now();
  std::uint32_t k = 0;
  double x = 1.0;
  for (int step = 0; step < 1 << 20; ++step) {
    k = next[k];
    x = x * 0.9999999 + double(k & 7);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return seconds + (x < 0 ? 1e-300 * double(k) : 0.0);
}

// One cycle through every slot (Sattolo's shuffle with a fixed LCG: the same probe on every
// CPU and every run).
std::vector<std::uint32_t> probeCycle() {
  std::vector<std::uint32_t> next(std::size_t(1) << 19);
  std::iota(next.begin(), next.end(), 0u);
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  for (std::size_t i = next.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const std::size_t j = std::size_t(state >> 33) % i;
    std::swap(next[i], next[j]);
  }
  return next;
}

bool pinTo(int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return sched_setaffinity(0, sizeof one, &one) == 0;
}

}  // namespace

std::vector<double> probeCpus(const std::vector<int>& cpus, int tries) {
  const std::vector<std::uint32_t> next = probeCycle();
  cpu_set_t saved;
  CPU_ZERO(&saved);
  const bool restore = sched_getaffinity(0, sizeof saved, &saved) == 0;
  std::vector<double> seconds;
  for (const int cpu : cpus) {
    if (!pinTo(cpu)) {
      seconds.push_back(-1);
      continue;
    }
    double best = probeOnce(next);  // also brings the buffer into this CPU's caches
    for (int t = 0; t < tries; ++t) best = std::min(best, probeOnce(next));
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
      const std::vector<std::uint32_t> next = probeCycle();  // each its own, as threads' structures are
      ready.fetch_add(1);
      while (ready.load() < n) std::this_thread::yield();
      if (!pinned) {
        finished.fetch_add(1);
        return;
      }
      // Keep probing until every thread has its tries, and count a probe only when no thread
      // had stopped by its end: each counted probe ran while all the others were running too.
      probeOnce(next);  // warm-up: brings the buffer into this CPU's caches
      double best = -1.0;
      for (int t = 0; finished.load() < n; ++t) {
        const double s = probeOnce(next);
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
