// HistoryRing: newest first, clamped to the oldest snapshot held, slots reused in place.
#include "core/history_ring.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

TEST(HistoryRing, BackCountsFromTheNewestAndClampsToTheOldest) {
  HistoryRing<int> ring;
  ring.Resize(3);
  EXPECT_TRUE(ring.empty());
  EXPECT_EQ(ring.Back(0), nullptr);
  ring.Push() = 10;
  EXPECT_EQ(*ring.Back(0), 10);
  EXPECT_EQ(*ring.Back(5), 10);  // only one held
  ring.Push() = 11;
  ring.Push() = 12;
  ring.Push() = 13;  // overwrites 10
  EXPECT_EQ(ring.size(), 3);
  EXPECT_EQ(ring.Newest(), 13);
  EXPECT_EQ(*ring.Back(1), 12);
  EXPECT_EQ(*ring.Back(2), 11);
  EXPECT_EQ(*ring.Back(9), 11);
  EXPECT_EQ(*ring.Back(-4), 13);
  ring.Clear();
  EXPECT_EQ(ring.Back(0), nullptr);
  EXPECT_EQ(ring.depth(), 3);
}

TEST(HistoryRing, SlotsAreReusedSoBuffersKeepTheirCapacity) {
  HistoryRing<std::vector<int>> ring;
  ring.Resize(2);
  ring.Push().assign(100, 1);
  ring.Push().assign(100, 2);
  std::vector<int>& reused = ring.Push();  // the first slot again
  EXPECT_EQ(reused.size(), 100u);
  EXPECT_EQ(reused[0], 1);
}

}  // namespace
}  // namespace sd
