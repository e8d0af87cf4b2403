// umvr-bench's benchmarks of the shared integrator alone (integrator_bench.cpp).
#pragma once

namespace umvr {

void registerIntegratorBenchmarks();

}  // namespace umvr
