// TargetTracker (perception/target_tracker.hpp): the next target moves forward past targets
// behind the ego or within the reached distance, stops at the last, and the five targets in
// the ego frame are padded with the last.
#include "perception/target_tracker.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

Route StraightTargets() {
  Route r;
  for (double x : {0.0, 20.0, 40.0}) {
    GnssTarget t;
    t.position = Vec2(x, 0.0);
    t.s = x;
    r.targets.push_back(t);
  }
  return r;
}

TEST(TargetTracker, MovesOnPastReachedTargetsAndPadsWithTheLast) {
  const Route route = StraightTargets();
  TargetTracker tracker(3.0);
  EXPECT_EQ(tracker.next(), -1);
  tracker.Update(&route, Pose2{-10.0, 0.0, 0.0});  // all ahead: the first is next
  EXPECT_EQ(tracker.next(), 0);
  EXPECT_FLOAT_EQ(tracker.targets_ego()[0], 10.0f);
  tracker.Update(&route, Pose2{-2.0, 0.0, 0.0});  // within 3 m of the first
  EXPECT_EQ(tracker.next(), 1);
  EXPECT_FLOAT_EQ(tracker.targets_ego()[0], 22.0f);
  EXPECT_FLOAT_EQ(tracker.targets_ego()[2], 42.0f);
  EXPECT_FLOAT_EQ(tracker.targets_ego()[8], 42.0f);  // padded with the last
  tracker.Update(&route, Pose2{50.0, 0.0, 0.0});     // past all: stops at the last
  EXPECT_EQ(tracker.next(), 2);
  EXPECT_FLOAT_EQ(tracker.targets_ego()[0], -10.0f);
  tracker.Update(&route, Pose2{-10.0, 0.0, 0.0});  // never moves back
  EXPECT_EQ(tracker.next(), 2);
  // Facing +y from below the first target: the second lies ahead and on the right (y < 0).
  tracker.Reset();
  tracker.Update(&route, Pose2{0.0, -10.0, kPi / 2});
  EXPECT_EQ(tracker.next(), 0);
  EXPECT_NEAR(tracker.targets_ego()[2], 10.0f, 1e-4);
  EXPECT_NEAR(tracker.targets_ego()[3], -20.0f, 1e-4);
  tracker.Update(nullptr, Pose2{});
  EXPECT_EQ(tracker.next(), -1);
  EXPECT_EQ(tracker.targets_ego()[0], 0.0f);
}

}  // namespace
}  // namespace sd
