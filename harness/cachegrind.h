// Simulated cache misses for machines without hardware counters (ARCHITECTURE.md §5): the run is
// repeated under valgrind's cache simulator and the result is labelled simulated.
//
// valgrind 3.19 (Debian 12) has no cachegrind client requests, so the render alone is
// selected with callgrind, which runs the same cache simulator (--cache-sim=yes): the child
// starts with instrumentation off and switches it on around each frame. Without
// <valgrind/callgrind.h> the whole process runs under cachegrind, and the result says so.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "run_args.h"

namespace umvr {

// Bracket the measured frame inside the valgrind child (no-ops outside valgrind).
void cacheSimulationStart();
void cacheSimulationStop();
bool cacheSimulationRenderOnly();  // false: the whole process is simulated

// Run `args` (its counters replaced) under valgrind; return the inner run's result JSON
// with "simulatedCache" added. Throws InputError when valgrind is missing or fails.
nlohmann::json runUnderCacheSimulator(const RunArgs& args, const std::string& scratchPrefix);

// Parse a callgrind/cachegrind output file's "events:" and "summary:"/"totals:" lines.
nlohmann::json parseCacheSimulatorOutput(const std::string& path);

}  // namespace umvr
