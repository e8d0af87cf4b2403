#include "cpu_choice.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>

namespace umvr {
namespace {

TEST(CpuChoice, AllowedCpusHoldTheOneWeRunOn) {
  const std::vector<int> cpus = allowedCpus();
  ASSERT_FALSE(cpus.empty());
  EXPECT_TRUE(std::is_sorted(cpus.begin(), cpus.end()));
  EXPECT_NE(std::find(cpus.begin(), cpus.end(), sched_getcpu()), cpus.end());
}

// Every allowed CPU gets a time, a CPU that cannot be used gets a negative one, and the
// caller's affinity is what it was.
TEST(CpuChoice, ProbeTimesEveryCpuAndRestoresTheAffinity) {
  std::vector<int> cpus = allowedCpus();
  const std::vector<int> before = cpus;
  cpus.push_back(CPU_SETSIZE + 7);
  const std::vector<double> seconds = probeCpus(cpus, 1);
  ASSERT_EQ(seconds.size(), cpus.size());
  for (std::size_t k = 0; k + 1 < cpus.size(); ++k) {
    EXPECT_GT(seconds[k], 0.0) << "cpu " << cpus[k];
    EXPECT_LT(seconds[k], 10.0) << "cpu " << cpus[k];
  }
  EXPECT_LT(seconds.back(), 0.0);
  EXPECT_EQ(allowedCpus(), before);
}

TEST(CpuChoice, FastestSkipsCpusThatCouldNotBeProbed) {
  EXPECT_EQ(fastest({0.3, -1, 0.2, 0.25}), 2);
  EXPECT_EQ(fastest({-1, 0.5}), 1);
  EXPECT_EQ(fastest({-1, -1}), -1);
  EXPECT_EQ(fastest({}), -1);
}

}  // namespace
}  // namespace umvr
