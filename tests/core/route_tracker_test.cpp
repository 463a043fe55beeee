// Tests for core/route_tracker: progress (passed waypoint, completion) never decreases,
// signed lateral error (+ = left of the route), heading error. Tiny hand-built T map.
#include "core/route_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/route_builder.hpp"
#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

using test::MakeTMap;
using test::TMap;

TEST(RouteTracker, ProgressNeverDecreasesWhenDrivingBackward) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "B"}, "straight");
  RouteTracker tr;
  tr.Reset(r, {10, 0, 0});
  EXPECT_EQ(tr.progress().passed, 10);
  EXPECT_NEAR(tr.progress().s, 10.0, 1e-9);
  for (int x = 11; x <= 30; ++x) tr.Update({static_cast<double>(x), 0, 0});
  EXPECT_EQ(tr.progress().passed, 30);
  EXPECT_NEAR(tr.progress().completion, 30.0 / r.length, 1e-9);
  int passed = tr.progress().passed;
  double completion = tr.progress().completion;
  for (double x = 29.5; x >= 5; x -= 0.5) {
    const RouteProgress& p = tr.Update({x, 0, kPi});
    ASSERT_EQ(p.passed, passed) << x;
    ASSERT_DOUBLE_EQ(p.completion, completion) << x;
    EXPECT_NEAR(p.s, x, 1e-6);  // where the ego is now does go back
    EXPECT_NEAR(std::abs(p.heading_error), kPi, 1e-9);
  }
  // A jump backward in one tick (out of the search window) leaves progress alone too.
  tr.Update({60, 0, 0});  // 15 m from any waypoint the window reaches: nothing passed
  EXPECT_EQ(tr.progress().passed, passed);
  // Forward again: progress resumes.
  for (int x = 6; x <= 45; ++x) tr.Update({static_cast<double>(x), 0, 0});
  EXPECT_EQ(tr.progress().passed, 45);
  EXPECT_GT(tr.progress().completion, completion);
}

TEST(RouteTracker, FarFromTheRouteNothingCountsAsPassed) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "B"}, "straight");
  RouteTracker tr;
  tr.Reset(r, {10, 0, 0});
  for (int x = 11; x <= 40; ++x) tr.Update({static_cast<double>(x), -6, 0});
  EXPECT_EQ(tr.progress().passed, 10);
  EXPECT_NEAR(tr.progress().s, 40.0, 1e-6);
  EXPECT_NEAR(tr.progress().lateral, -6.0, 1e-6);
  EXPECT_NEAR(tr.progress().distance(), 6.0, 1e-6);
}

TEST(RouteTracker, LateralIsPositiveLeftOfTheRoute) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "C"}, "left");
  RouteTracker tr;
  tr.Reset(r, {50, 2, 0.2});
  EXPECT_NEAR(tr.progress().lateral, 2.0, 1e-6);  // east-bound: +y is left
  EXPECT_NEAR(tr.progress().heading_error, 0.2, 1e-9);
  tr.Update({51, -1.5, -0.1});
  EXPECT_NEAR(tr.progress().lateral, -1.5, 1e-6);
  EXPECT_NEAR(tr.progress().heading_error, -0.1, 1e-9);
  // Follow the route round the turn to the north-bound C.
  for (const RouteWaypoint& w : r.waypoints)
    if (w.s > 52 && w.s < 150) tr.Update({w.position.x(), w.position.y(), w.yaw});
  tr.Update({98, 52, kPi / 2});  // north-bound: -x (west) is left
  EXPECT_NEAR(tr.progress().lateral, 2.0, 1e-6);
  EXPECT_NEAR(tr.progress().s, r.waypoints[0].s + 95 + t.map.lanes[t.via_left].length + 47, 0.05);
  tr.Update({102.5, 52, kPi / 2});
  EXPECT_NEAR(tr.progress().lateral, -2.5, 1e-6);
  EXPECT_NEAR(tr.progress().distance_to_goal, (Vec2(102.5, 52) - r.waypoints.back().position).norm(), 1e-9);
}

TEST(RouteTracker, CompletionReachesNearlyOneAtTheGoal) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "B"}, "straight");
  RouteTracker tr;
  tr.Reset(r, {0, 0, 0});
  EXPECT_DOUBLE_EQ(tr.progress().completion, 0.0);
  for (int x = 1; x <= 200; ++x) tr.Update({static_cast<double>(x), 0, 0});
  EXPECT_EQ(tr.progress().passed, static_cast<int>(r.waypoints.size()) - 1);
  EXPECT_GT(tr.progress().completion, 0.99);
  EXPECT_LE(tr.progress().completion, 1.0);
  EXPECT_NEAR(tr.progress().distance_to_goal, 0.0, 1e-6);
}

}  // namespace
}  // namespace sd
