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

}  // namespace
}  // namespace umvr
