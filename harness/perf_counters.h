// Hardware counters around the render only (ARCHITECTURE.md §5): cycles, instructions, L1D reads
// and read misses, LLC references and misses, through perf_event_open, counting the calling
// thread and every thread it starts afterwards (inherit). Where the machine has no counters
// (many VMs) `available()` is false with the reason, and no numbers are reported at all.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace umvr {

class PerfCounters {
 public:
  PerfCounters();  // opens the counters, disabled
  ~PerfCounters();
  PerfCounters(const PerfCounters&) = delete;
  PerfCounters& operator=(const PerfCounters&) = delete;

  bool available() const { return !events_.empty(); }
  const std::string& unavailableReason() const { return reason_; }
  void start();  // enable (counts accumulate over start/stop pairs)
  void stop();
  // {"available": true, "source": ..., "events": {name: count}, "missing": [...]} or
  // {"available": false, "reason": ...}; counts are scaled when the kernel multiplexed.
  nlohmann::json report(int frames) const;

 private:
  struct Event {
    std::string name;
    int fd;
  };
  std::vector<Event> events_;
  std::vector<std::string> missing_;
  std::string reason_;
};

}  // namespace umvr
