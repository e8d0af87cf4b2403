#include "cpu_choice.h"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <numeric>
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

}  // namespace

std::vector<double> probeCpus(const std::vector<int>& cpus, int tries) {
  // One cycle through every slot (Sattolo's shuffle with a fixed LCG: the same probe on every
  // CPU and every run).
  std::vector<std::uint32_t> next(std::size_t(1) << 19);
  std::iota(next.begin(), next.end(), 0u);
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  for (std::size_t i = next.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const std::size_t j = std::size_t(state >> 33) % i;
    std::swap(next[i], next[j]);
  }
  cpu_set_t saved;
  CPU_ZERO(&saved);
  const bool restore = sched_getaffinity(0, sizeof saved, &saved) == 0;
  std::vector<double> seconds;
  for (const int cpu : cpus) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    if (cpu < 0 || cpu >= CPU_SETSIZE || sched_setaffinity(0, sizeof one, &one) != 0) {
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

int fastest(const std::vector<double>& seconds) {
  int best = -1;
  for (int k = 0; k < int(seconds.size()); ++k)
    if (seconds[std::size_t(k)] >= 0 && (best < 0 || seconds[std::size_t(k)] < seconds[std::size_t(best)])) best = k;
  return best;
}

}  // namespace umvr
