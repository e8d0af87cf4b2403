#include "matrix_eta.h"

#include <gtest/gtest.h>

namespace umvr {
namespace {

TEST(MatrixEta, UnknownUntilACellIsDone) {
  MatrixEta eta;
  EXPECT_LT(eta.estimateSeconds({"vfray", "blunt", 512.0 * 512}), 0);
  EXPECT_LT(eta.remainingSeconds({{"vfray", "blunt", 512.0 * 512}}), 0);
  EXPECT_EQ(eta.remainingSeconds({}), 0);
}

TEST(MatrixEta, ScalesWithPixelsAndPrefersTheSameAlgorithmAndDataset) {
  MatrixEta eta;
  eta.done({"vfray", "blunt", 512.0 * 512}, 2.0);
  eta.done({"zsweep", "blunt", 512.0 * 512}, 10.0);
  eta.done({"vfray", "spx", 512.0 * 512}, 6.0);
  // Same algorithm and dataset: four times the pixels, four times the time.
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"vfray", "blunt", 1024.0 * 1024}), 8.0);
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"zsweep", "blunt", 1024.0 * 1024}), 40.0);
  // No zsweep on spx yet: the spx cells done (vfray), per pixel.
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"zsweep", "spx", 1024.0 * 1024}), 24.0);
  // A new dataset: the algorithm's cells on every dataset.
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"vfray", "post", 512.0 * 512}), 4.0);
  // Nothing similar at all: every cell done.
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"meray", "post", 512.0 * 512}), 6.0);
  EXPECT_DOUBLE_EQ(eta.remainingSeconds({{"vfray", "blunt", 1024.0 * 1024}, {"zsweep", "blunt", 512.0 * 512}}), 18.0);
}

// Repeats count as work: a cell of 3 frames costs three of one frame of the same size.
TEST(MatrixEta, CountsFrames) {
  MatrixEta eta;
  eta.done({"vfray", "blunt", 512.0 * 512, 3}, 6.0);
  EXPECT_DOUBLE_EQ(eta.estimateSeconds({"vfray", "blunt", 1024.0 * 1024, 1}), 8.0);
}

// The estimate that decides whether a cell can finish in the time limit: only a smaller image
// of the same algorithm and group, the largest one done.
TEST(MatrixEta, EstimatesFromTheLargestSmallerCellOfTheSameAlgorithmAndGroup) {
  MatrixEta eta;
  EXPECT_LT(eta.estimateFromSmaller({"zsweep", "spx", 1024.0 * 1024}), 0);
  eta.done({"zsweep", "spx", 512.0 * 512, 3}, 30.0);
  eta.done({"zsweep", "spx", 1024.0 * 1024, 3}, 180.0);
  eta.done({"vfray", "spx", 2048.0 * 2048, 3}, 1.0);
  eta.done({"zsweep", "blunt", 2048.0 * 2048, 3}, 1.0);
  EXPECT_DOUBLE_EQ(eta.estimateFromSmaller({"zsweep", "spx", 2048.0 * 2048, 1}), 240.0);
  EXPECT_LT(eta.estimateFromSmaller({"zsweep", "spx", 512.0 * 512}), 0) << "nothing smaller";
  EXPECT_LT(eta.estimateFromSmaller({"meray", "spx", 2048.0 * 2048}), 0);
  // With its render time known, only that part grows: 2 s of loading stay 2 s.
  eta.done({"bunyk", "spx", 512.0 * 512, 1}, 3.0, 1.0);
  EXPECT_DOUBLE_EQ(eta.estimateFromSmaller({"bunyk", "spx", 1024.0 * 1024, 2}), 2.0 + 8.0);
}

}  // namespace
}  // namespace umvr
