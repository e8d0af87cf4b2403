// Which CPU a one-thread cell runs on. On a virtual machine the host may serve one virtual
// CPU more slowly than another for minutes at a time: on the 2-core VM of results/ the same
// VF-Ray frame (Blunt 512²) took 0.36 s on CPU 0 and 0.24 s on CPU 1, run after run, with
// nothing else running and no steal time reported. Unpinned, a cell lands on either, and a
// time ratio between two cells measures the CPUs. So the matrix probes every CPU it may use
// just before a cell and runs the cell on the fastest.
#pragma once
#include <vector>

namespace umvr {

// The CPUs this process may run on (its affinity mask), in increasing order.
std::vector<int> allowedCpus();

// Seconds a fixed probe (dependent reads over 2 MiB and a floating-point chain, about 15 ms)
// takes on each of `cpus`, the best of `tries`, measured by pinning the calling thread to
// each in turn; its affinity is restored. A CPU it cannot run on gets a negative time.
std::vector<double> probeCpus(const std::vector<int>& cpus, int tries = 3);

// The index into `seconds` of the smallest non-negative time; -1 when there is none.
int fastest(const std::vector<double>& seconds);

}  // namespace umvr
