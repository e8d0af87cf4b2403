#include "matrix_eta.h"

#include "matrix_config.h"

namespace umvr {

EtaCell etaCellOf(const MatrixCell& cell) {
  int width = 0, height = 0;
  parseSize(cell.run.scene.size, width, height);
  return {cell.run.algorithm, cell.run.dataset + "/" + cell.run.counters, double(width) * double(height)};
}

void MatrixEta::done(const EtaCell& cell, double seconds) { done_.push_back({cell, seconds}); }

double MatrixEta::estimateSeconds(const EtaCell& cell) const {
  // Seconds per pixel of the done cells that match, from the most similar level down.
  for (int level = 0; level < 4; ++level) {
    double seconds = 0, pixels = 0;
    for (const Done& d : done_) {
      const bool sameAlgorithm = d.cell.algorithm == cell.algorithm, sameGroup = d.cell.group == cell.group;
      const bool match = level == 0 ? sameAlgorithm && sameGroup : level == 1 ? sameGroup : level == 2 ? sameAlgorithm : true;
      if (match) seconds += d.seconds, pixels += d.cell.pixels;
    }
    if (pixels > 0) return seconds / pixels * cell.pixels;
  }
  return -1;
}

double MatrixEta::remainingSeconds(const std::vector<EtaCell>& left) const {
  double sum = 0;
  for (const EtaCell& c : left) {
    const double s = estimateSeconds(c);
    if (s < 0) return -1;
    sum += s;
  }
  return sum;
}

}  // namespace umvr
