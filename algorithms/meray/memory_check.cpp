#include "memory_check.h"

#include <cmath>

namespace umvr {
namespace {

bool close(std::uint64_t reported, std::uint64_t counted, double tolerance) {
  const double diff = std::fabs(double(reported) - double(counted));
  return diff <= tolerance * double(counted) || diff == 0;
}

}  // namespace

std::string memoryMismatch(const MemoryReport& report, const CountingResource& memory, double tolerance) {
  std::string out;
  for (const auto* named : memory.structures()) {
    const MemoryEntry* e = report.find(named->name());
    if (!e) {
      out += named->name() + ": allocated but not in memory(); ";
      continue;
    }
    if (!close(e->currentBytes, named->currentBytes(), tolerance))
      out += e->name + ": current " + std::to_string(e->currentBytes) + " reported, " +
             std::to_string(named->currentBytes()) + " counted; ";
    if (!close(e->peakBytes, named->peakBytes(), tolerance))
      out += e->name + ": peak " + std::to_string(e->peakBytes) + " reported, " + std::to_string(named->peakBytes()) +
             " counted; ";
    if (e->account != named->account()) out += e->name + ": reported in another account than allocated; ";
  }
  for (const MemoryEntry& e : report.entries)
    if (!memory.find(e.name) && (e.currentBytes || e.peakBytes)) out += e.name + ": reported but never allocated; ";
  if (!close(report.statisticsPeakBytes, memory.statisticsPeakBytes(), tolerance))
    out += "statistics peak " + std::to_string(report.statisticsPeakBytes) + " reported, " +
           std::to_string(memory.statisticsPeakBytes()) + " counted; ";
  if (!close(report.peakTotalBytes, memory.peakBytes(), tolerance))
    out += "peak total " + std::to_string(report.peakTotalBytes) + " reported, " + std::to_string(memory.peakBytes()) +
           " counted; ";
  return out;
}

}  // namespace umvr
