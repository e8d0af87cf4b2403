#include "screen_order.h"

#include <gtest/gtest.h>

#include <vector>

namespace umvr {
namespace {

// Every pixel once, blocks whole before the next one starts, and the keys rising in the
// visiting order: the two halves of the one order agree, also on images and ranges that are
// not multiples of the block.
TEST(ScreenOrder, VisitsEveryPixelOnceInBlocksWithRisingKeys) {
  for (const auto& [w, h] : {std::pair{16, 16}, std::pair{13, 10}, std::pair{1, 9}, std::pair{21, 1}}) {
    std::vector<int> seen(std::size_t(w * h), 0);
    std::vector<std::pair<int, int>> visits;
    forEachPixelInScreenOrder(PixelRange{0, w - 1, 0, h - 1}, [&](int i, int j) {
      ++seen[std::size_t(j * w + i)];
      visits.emplace_back(i, j);
    });
    for (int count : seen) EXPECT_EQ(count, 1) << w << "x" << h;
    for (std::size_t k = 1; k < visits.size(); ++k) {
      const auto [i0, j0] = visits[k - 1];
      const auto [i1, j1] = visits[k];
      EXPECT_LT(screenOrderKey(i0, j0, w), screenOrderKey(i1, j1, w)) << w << "x" << h << " at " << k;
    }
  }
  // A full block's 64 pixels come one after the other: the second block starts at key 64.
  EXPECT_EQ(screenOrderKey(7, 7, 16), 63u);
  EXPECT_EQ(screenOrderKey(8, 0, 16), 64u);
  EXPECT_EQ(screenOrderKey(0, 8, 16), 128u);
}

// A range inside an image (a thread's tile, a face's box), aligned to the blocks or not, is
// visited once per pixel in the image's order.
TEST(ScreenOrder, ARangeIsVisitedInTheImagesOrder) {
  const int w = 40;
  std::vector<std::pair<int, int>> visits;
  forEachPixelInScreenOrder(PixelRange{5, 27, 3, 30}, [&](int i, int j) {
    EXPECT_TRUE(i >= 5 && i <= 27 && j >= 3 && j <= 30) << i << "," << j;
    visits.emplace_back(i, j);
  });
  ASSERT_EQ(visits.size(), std::size_t(23 * 28));
  for (std::size_t k = 1; k < visits.size(); ++k)
    EXPECT_LT(screenOrderKey(visits[k - 1].first, visits[k - 1].second, w),
              screenOrderKey(visits[k].first, visits[k].second, w));
}

}  // namespace
}  // namespace umvr
