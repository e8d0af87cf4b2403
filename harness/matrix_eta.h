// The matrix's estimate of the time left: each remaining cell is priced from the cells
// already done (in this run or an earlier one), per pixel and frame, preferring the most similar ones (same algorithm and dataset, then
// same dataset, same algorithm, any), so that a 2048² cell is not priced like a 512² one.
#pragma once
#include <string>
#include <vector>

namespace umvr {

struct MatrixCell;

struct EtaCell {
  std::string algorithm;
  std::string group;  // what else changes the cost: dataset and counters mode
  double pixels = 0;
  double frames = 1;  // the cell's repeats
};

EtaCell etaCellOf(const MatrixCell& cell);

class MatrixEta {
 public:
  // A cell done in `seconds`, of which `renderSeconds` (all its frames; negative when not
  // known) grow with the image and the rest (loading, preprocessing) does not.
  void done(const EtaCell& cell, double seconds, double renderSeconds = -1);
  // Estimated seconds of one cell; negative while nothing comparable is done.
  double estimateSeconds(const EtaCell& cell) const;
  // Seconds of `cell` from the largest smaller done cell of its own algorithm and group: its
  // render time scaled by pixels and frames, plus the rest as it was; negative when there is
  // none. Linear in pixels: it underestimates what grows faster (ZSweep's lists).
  double estimateFromSmaller(const EtaCell& cell) const;
  // Sum over `left`; negative when any cell has no estimate.
  double remainingSeconds(const std::vector<EtaCell>& left) const;

 private:
  struct Done {
    EtaCell cell;
    double seconds;
    double renderSeconds;
  };
  std::vector<Done> done_;
};

}  // namespace umvr
