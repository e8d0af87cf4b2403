// What each MPI rank of one frame reports (time, memory, work), gathered on rank 0 into the
// result's "ranks" list, so that a sort-first run shows its balance and its per-rank memory.
#pragma once
#include <nlohmann/json.hpp>

#include "../algorithms/common/memory.h"
#include "../algorithms/common/stats.h"
#include "mpi_session.h"

namespace umvr {

// One rank's record: its own render seconds (a number, or a timing object from timingJson),
// its peak RSS and heap, and the work its share did.
nlohmann::json rankRecord(const MpiSession& mpi, const nlohmann::json& renderSeconds, const CountingResource& memory,
                          const FrameStats& stats);

// Every rank's record in rank order on rank 0; null on the others.
nlohmann::json gatherRankRecords(const MpiSession& mpi, const nlohmann::json& mine);

// Put the frame totals of the ranks (rays, cellSteps, unresolvedPixels) into `frame` (rank
// 0's toJson(FrameStats)); its other counters stay rank 0's share.
void addRankTotals(nlohmann::json& frame, const nlohmann::json& ranks);

}  // namespace umvr
