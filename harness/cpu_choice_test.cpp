#include "cpu_choice.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace umvr {
namespace {

TEST(CpuChoice, AllowedCpusHoldTheOneWeRunOn) {
  const std::vector<int> cpus = allowedCpus();
  ASSERT_FALSE(cpus.empty());
  EXPECT_TRUE(std::is_sorted(cpus.begin(), cpus.end()));
  EXPECT_NE(std::find(cpus.begin(), cpus.end(), sched_getcpu()), cpus.end());
}

// Every allowed CPU gets a time from `probe`, a CPU that cannot be used (`bad`) a negative one,
// and the caller's affinity is what it was.
template <class Probe>
void expectATimePerAllowedCpu(Probe probe, int bad) {
  std::vector<int> cpus = allowedCpus();
  const std::vector<int> before = cpus;
  cpus.push_back(bad);
  const std::vector<double> seconds = probe(cpus);
  ASSERT_EQ(seconds.size(), cpus.size());
  for (std::size_t k = 0; k + 1 < cpus.size(); ++k) {
    EXPECT_GT(seconds[k], 0.0) << "cpu " << cpus[k];
    EXPECT_LT(seconds[k], 10.0) << "cpu " << cpus[k];
  }
  EXPECT_LT(seconds.back(), 0.0);
  EXPECT_EQ(allowedCpus(), before);
}

TEST(CpuChoice, ProbeTimesEveryCpuAndRestoresTheAffinity) {
  expectATimePerAllowedCpu([](const std::vector<int>& cpus) { return probeCpus(cpus, 1); }, CPU_SETSIZE + 7);
}

TEST(CpuChoice, MemoryProbeTimesEveryCpuAndRestoresTheAffinity) {
  expectATimePerAllowedCpu([](const std::vector<int>& cpus) { return probeCpus(cpus, 1, ProbeKind::Memory); }, -1);
}

// The throughput loop is not folded away or vectorised: 2^25 turns with a branch each take at
// least a cycle apiece, over 5 ms at any clock below 6 GHz.
TEST(CpuChoice, ThroughputProbeTimesEveryCpuAndRunsItsLoop) {
  expectATimePerAllowedCpu([](const std::vector<int>& cpus) { return probeCpus(cpus, 1, ProbeKind::Throughput); },
                           CPU_SETSIZE);
  for (const double s : probeCpus(allowedCpus(), 1, ProbeKind::Throughput)) EXPECT_GT(s, 5e-3);
}

// The memory probe's cycle reads each stride-th slot once before it comes back to slot 0 (a
// shorter cycle would stay in a cache and measure nothing), and never lands between them.
TEST(CpuChoice, StrideCycleVisitsEveryStrideSlotOnce) {
  for (const std::size_t stride : {std::size_t(1), std::size_t(16)}) {
    const std::size_t slots = 4096, n = slots / stride;
    const std::vector<std::uint32_t> next = strideCycle(slots, stride);
    ASSERT_EQ(next.size(), slots);
    std::vector<bool> seen(slots, false);
    std::uint32_t k = 0;
    for (std::size_t step = 0; step < n; ++step) {
      ASSERT_EQ(k % stride, 0u) << "step " << step;
      ASSERT_FALSE(seen[k]) << "slot " << k << " again at step " << step << " of " << n;
      seen[k] = true;
      k = next[k];
    }
    EXPECT_EQ(k, 0u) << "stride " << stride;
    // Not the identity order either: consecutive reads are not neighbours in memory.
    std::size_t adjacent = 0;
    for (std::size_t i = 0; i < slots; i += stride) adjacent += next[i] == i + stride;
    EXPECT_LT(adjacent, n / 16) << "stride " << stride;
  }
}

// All at once (each counted probe overlapped the others').
TEST(CpuChoice, ProbeTogetherTimesEveryCpu) {
  expectATimePerAllowedCpu([](const std::vector<int>& cpus) { return probeCpusTogether(cpus, 2); }, -3);
}

// The ceiling is each CPU's share of the fastest lone CPU's speed, summed; CPUs without a time
// add nothing.
TEST(CpuChoice, CeilingSumsEachCpusSpeedTogetherOverTheFastestAlone) {
  EXPECT_DOUBLE_EQ(parallelCeiling({0.02, 0.01}, {0.02, 0.0125}), 0.5 + 0.8);
  EXPECT_DOUBLE_EQ(parallelCeiling({0.01, 0.01}, {0.01, 0.01}), 2.0);
  EXPECT_DOUBLE_EQ(parallelCeiling({-1, 0.01}, {-1, 0.02}), 0.5);
  EXPECT_DOUBLE_EQ(parallelCeiling({-1}, {-1}), 0.0);
}

TEST(CpuChoice, FastestSkipsCpusThatCouldNotBeProbed) {
  EXPECT_EQ(fastest({0.3, -1, 0.2, 0.25}), 2);
  EXPECT_EQ(fastest({-1, 0.5}), 1);
  EXPECT_EQ(fastest({-1, -1}), -1);
  EXPECT_EQ(fastest({}), -1);
}

// `umvr cpus --json`, which the scaling report reads: one time alone, one together and one of
// the memory and throughput probes per allowed CPU, and their ceiling; a bad --tries is refused, naming the option.
TEST(CpusCommand, JsonHasEveryAllowedCpuAloneAndTogether) {
  const std::string cmd = std::string("'") + UMVR_EXE + "' cpus --json --tries 1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  ASSERT_EQ(::pclose(pipe), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  const std::vector<int> cpus = j.at("cpus").get<std::vector<int>>();
  EXPECT_EQ(cpus, allowedCpus());
  ASSERT_EQ(j.at("aloneSeconds").size(), cpus.size());
  ASSERT_EQ(j.at("togetherSeconds").size(), cpus.size());
  ASSERT_EQ(j.at("memorySeconds").size(), cpus.size());
  ASSERT_EQ(j.at("throughputSeconds").size(), cpus.size());
  for (std::size_t k = 0; k < cpus.size(); ++k) {
    EXPECT_GT(j["aloneSeconds"][k].get<double>(), 0.0);
    EXPECT_GT(j["togetherSeconds"][k].get<double>(), 0.0);
    EXPECT_GT(j["memorySeconds"][k].get<double>(), 0.0);
    EXPECT_GT(j["throughputSeconds"][k].get<double>(), 0.0);
  }
  EXPECT_DOUBLE_EQ(j.at("ceiling").get<double>(), parallelCeiling(j["aloneSeconds"].get<std::vector<double>>(),
                                                                   j["togetherSeconds"].get<std::vector<double>>()));
  const std::string bad = std::string("'") + UMVR_EXE + "' cpus --tries 0 2>&1";
  pipe = ::popen(bad.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  out.clear();
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << out;
  EXPECT_NE(out.find("--tries"), std::string::npos) << out;
}

}  // namespace
}  // namespace umvr
