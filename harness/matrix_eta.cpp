#include "matrix_eta.h"

#include "matrix_config.h"

#include <algorithm>

namespace umvr {

EtaCell etaCellOf(const MatrixCell& cell) {
  int width = 0, height = 0;
  parseSize(cell.run.scene.size, width, height);
  return {cell.run.algorithm, cell.run.dataset + "/" + cell.run.counters, double(width) * double(height),
          double(cell.run.repeat)};
}

void MatrixEta::done(const EtaCell& cell, double seconds, double renderSeconds) {
  done_.push_back({cell, seconds, renderSeconds});
}

double MatrixEta::estimateSeconds(const EtaCell& cell) const {
  // Seconds per pixel and frame of the done cells that match, from the most similar level down.
  for (int level = 0; level < 4; ++level) {
    double seconds = 0, work = 0;
    for (const Done& d : done_) {
      const bool sameAlgorithm = d.cell.algorithm == cell.algorithm, sameGroup = d.cell.group == cell.group;
      const bool match = level == 0 ? sameAlgorithm && sameGroup : level == 1 ? sameGroup : level == 2 ? sameAlgorithm : true;
      if (match) seconds += d.seconds, work += d.cell.pixels * d.cell.frames;
    }
    if (work > 0) return seconds / work * cell.pixels * cell.frames;
  }
  return -1;
}

double MatrixEta::estimateFromSmaller(const EtaCell& cell) const {
  const Done* largest = nullptr;
  for (const Done& d : done_)
    if (d.cell.algorithm == cell.algorithm && d.cell.group == cell.group && d.cell.pixels < cell.pixels &&
        (!largest || d.cell.pixels > largest->cell.pixels))
      largest = &d;
  if (!largest) return -1;
  const double render = largest->renderSeconds >= 0 ? std::min(largest->renderSeconds, largest->seconds) : largest->seconds;
  return largest->seconds - render + render / (largest->cell.pixels * largest->cell.frames) * cell.pixels * cell.frames;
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
