// Which CPU a one-thread cell runs on. On a virtual machine the host may serve one virtual
// CPU more slowly than another for minutes at a time: on the 2-core VM of results/ the same
// VF-Ray frame (Blunt 512²) took 0.36 s on CPU 0 and 0.24 s on CPU 1, run after run, with
// nothing else running and no steal time reported. Unpinned, a cell lands on either, and a
// time ratio between two cells measures the CPUs. So the matrix probes every CPU it may use
// just before a cell and runs the cell on the fastest.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace umvr {

// The CPUs this process may run on (its affinity mask), in increasing order.
std::vector<int> allowedCpus();

// What a probe exercises. Cache: dependent reads over 2 MiB with a floating-point chain beside
// them (about 15 ms), the L2/L3 traffic of a renderer's cell walk. Memory: dependent reads of
// one word per cache line in a random cycle through 64 MiB (about 25 ms), so nearly every read
// misses every cache and the TLB, as the scattered lists of a large image do. A slow host
// period can slow memory far more than compute: in one stretch ZSweep's 4096² cells ran up to
// 38 % slow while the cache probe stayed within its noise (stop 19). Throughput: 2^25 turns of
// an integer loop with a branch that follows a fixed 64-bit pattern (about 16 ms), bound by how
// many instructions a cycle the core issues, not by any latency. It is the one that sees a core
// shared with another tenant's busy hyperthread, which halves the issue rate and leaves
// latencies alone: in such a stretch VF-Ray's frames ran 1.55x slow, this probe 1.60x, the
// cache probe 1.29x and the memory probe 1.05x (results/perf.md, "Stop 21").
enum class ProbeKind { Cache, Memory, Throughput };

// Seconds a fixed probe of `kind` takes on each of `cpus`, the best of `tries`, measured by
// pinning the calling thread to each in turn; its affinity is restored. A CPU it cannot run on
// gets a negative time.
std::vector<double> probeCpus(const std::vector<int>& cpus, int tries = 3, ProbeKind kind = ProbeKind::Cache);

// The memory probe's cycle: next[k] is the slot read after slot k, for every `stride`-th slot
// of `slots` (the others are 0); from slot 0 it visits each of them once before it returns.
// Built for each probe call and freed after it (64 MiB with the probe's sizes); exposed for its test.
std::vector<std::uint32_t> strideCycle(std::size_t slots, std::size_t stride);

// Seconds the same probe takes on each of `cpus` when all of them run it at once (one thread
// pinned to each, best of `tries` probes that overlapped every other thread's): beside
// probeCpus' times alone, how much one busy CPU slows another (a shared core, cache or host).
// A CPU it cannot run on gets a negative time.
std::vector<double> probeCpusTogether(const std::vector<int>& cpus, int tries = 3);

// The speedup the probe itself gets from running on every CPU at once, over running alone on
// the fastest: the sum of fastest-alone / together over the CPUs. A renderer whose frame
// scales like the probe's work cannot do better on this machine (2 for two equal, idle cores).
double parallelCeiling(const std::vector<double>& alone, const std::vector<double>& together);

// The index into `seconds` of the smallest non-negative time; -1 when there is none.
int fastest(const std::vector<double>& seconds);

}  // namespace umvr
