#include "rank_report.h"

#include "child_process.h"

namespace umvr {

nlohmann::json rankRecord(const MpiSession& mpi, const nlohmann::json& renderSeconds, const CountingResource& memory,
                          const FrameStats& stats) {
  return {{"rank", mpi.rank()},
          {"threads", stats.threads},
          {"share", mpi.shareMode()},
          {"framePieces", mpi.framePieces()},
          {"piecesClaimed", mpi.piecesClaimed()},
          {"renderSeconds", renderSeconds},
          {"selfPeakRssBytes", selfPeakRssBytes()},
          {"heapPeakBytes", memory.peakBytes()},
          {"rays", stats.rays},
          {"cellSteps", stats.cellSteps},
          {"unresolvedPixels", stats.unresolvedPixels}};
}

nlohmann::json gatherRankRecords(const MpiSession& mpi, const nlohmann::json& mine) {
  const std::vector<std::string> texts = mpi.gatherOnRoot(mine.dump());
  if (!mpi.root()) return nullptr;
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& t : texts) all.push_back(nlohmann::json::parse(t));
  return all;
}

void addRankTotals(nlohmann::json& frame, const nlohmann::json& ranks) {
  for (const char* key : {"rays", "cellSteps", "unresolvedPixels"}) {
    std::uint64_t sum = 0;
    for (const auto& r : ranks) sum += r.value(key, std::uint64_t(0));
    frame[key] = sum;
  }
  frame["countersOfRank0"] = "every counter but rays, cellSteps and unresolvedPixels is rank 0's share";
}

}  // namespace umvr
