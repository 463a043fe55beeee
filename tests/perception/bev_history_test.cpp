// BevHistory (perception/bev_history.hpp): one snapshot per push in a ring of its depth,
// lookups back in time clamped to the oldest kept, only the pushed classes' planes copied.
#include "perception/bev_history.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

TEST(BevHistory, RingKeepsTheDepthAndClampsToTheOldest) {
  BevHistory h;
  h.Resize(3);
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(h.Back(0), nullptr);
  // Three classes of 2-byte planes; the history keeps classes 2 and 0, in that order.
  std::vector<std::uint8_t> bev = {10, 11, 20, 21, 30, 31};
  const std::vector<int> classes = {2, 0};
  h.Push(0, Pose2{1, 0, 0}, false, bev.data(), classes, 2);
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.Back(5)->tick, 0);  // clamped to the only one
  EXPECT_EQ(h.Back(0)->dyn, (std::vector<std::uint8_t>{30, 31, 10, 11}));
  for (int t = 1; t <= 4; ++t) h.Push(t, Pose2{1.0 + t, 0, 0}, t % 2 == 1, bev.data(), classes, 2);
  EXPECT_EQ(h.Back(0)->tick, 4);
  EXPECT_TRUE(h.Back(1)->stop == true && h.Back(1)->tick == 3);
  EXPECT_EQ(h.Back(2)->tick, 2);
  EXPECT_EQ(h.Back(9)->tick, 2);   // the oldest of 3 kept
  EXPECT_EQ(h.Back(-1)->tick, 4);  // never ahead of the newest
  EXPECT_EQ(h.Back(2)->pose.x, 3.0);
  h.Clear();
  EXPECT_TRUE(h.empty());
}

}  // namespace
}  // namespace sd
