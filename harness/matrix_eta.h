// The matrix's estimate of the time left: each remaining cell is priced from the cells
// already done, per pixel, preferring the most similar ones (same algorithm and dataset, then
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
};

EtaCell etaCellOf(const MatrixCell& cell);

class MatrixEta {
 public:
  void done(const EtaCell& cell, double seconds);
  // Estimated seconds of one cell; negative while nothing comparable is done.
  double estimateSeconds(const EtaCell& cell) const;
  // Sum over `left`; negative when any cell has no estimate.
  double remainingSeconds(const std::vector<EtaCell>& left) const;

 private:
  struct Done {
    EtaCell cell;
    double seconds;
  };
  std::vector<Done> done_;
};

}  // namespace umvr
