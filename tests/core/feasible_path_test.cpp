// Tests for core/feasible_path: corners tighter than the turning circle are rounded inside by
// at most max_shift, gentle bends and straights stay as they are, and the waypoints keep
// their s, lane and speed limit.
#include "core/feasible_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sd {
namespace {

// 20 m east to the origin, a right turn of 90 degrees at `radius`, then 20 m south; one
// waypoint per `step` metres of arc.
std::vector<RouteWaypoint> RightTurn(double radius, double step = 1.0) {
  std::vector<RouteWaypoint> wps;
  const double arc = 0.5 * std::numbers::pi * radius;
  const double total = 20.0 + arc + 20.0;
  for (double s = 0; s <= total + 1e-9; s += step) {
    RouteWaypoint w;
    w.s = s;
    w.lane = s < 20.0 ? 0 : (s < 20.0 + arc ? 1 : 2);
    w.speed_limit = 8.0 + w.lane;
    if (s < 20.0) {
      w.position = Vec2(s - 20.0, 0.0);
      w.yaw = 0.0;
    } else if (s < 20.0 + arc) {
      const double a = (s - 20.0) / radius;  // turned so far
      w.position = Vec2(radius * std::sin(a), -radius * (1.0 - std::cos(a)));
      w.yaw = -a;
    } else {
      w.position = Vec2(radius, -radius - (s - 20.0 - arc));
      w.yaw = -0.5 * std::numbers::pi;
    }
    wps.push_back(w);
  }
  return wps;
}

double MaxCurvature(const std::vector<RouteWaypoint>& wps) {
  double worst = 0;
  for (int k = 0; k < static_cast<int>(wps.size()); ++k) worst = std::max(worst, std::abs(PathCurvature(wps, k)));
  return worst;
}

double MaxShift(const std::vector<RouteWaypoint>& a, const std::vector<RouteWaypoint>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k].position - b[k].position).norm());
  return worst;
}

TEST(FeasiblePath, CurvatureOfAnArcIsOneOverItsRadiusSignedByTheTurn) {
  const std::vector<RouteWaypoint> wps = RightTurn(5.0);
  const int mid = static_cast<int>(wps.size()) / 2;
  EXPECT_NEAR(PathCurvature(wps, mid), -1.0 / 5.0, 0.01);
  EXPECT_DOUBLE_EQ(PathCurvature(wps, 5), 0.0);  // on the straight
  EXPECT_DOUBLE_EQ(PathCurvature(wps, 0), 0.0);  // no neighbours two back
}

TEST(FeasiblePath, ATightCornerIsRoundedInsideWithinTheShift) {
  const std::vector<RouteWaypoint> wps = RightTurn(2.0);
  FeasiblePathConfig config;
  config.min_radius = 4.6;
  config.max_shift = 1.5;
  const std::vector<RouteWaypoint> path = FeasiblePath(wps, config);
  ASSERT_EQ(path.size(), wps.size());
  EXPECT_GT(MaxCurvature(wps), 0.45);
  EXPECT_LE(MaxCurvature(path), 1.0 / config.min_radius + 1e-9);
  EXPECT_LE(MaxShift(wps, path), config.max_shift + 1e-9);
  // The corner's apex moves towards the turn's centre (south-east of the arc), i.e. inside.
  const int mid = static_cast<int>(wps.size()) / 2;
  const Vec2 centre(0.0, -2.0);
  EXPECT_LT((path[mid].position - centre).norm(), (wps[mid].position - centre).norm() - 0.3);
  // The far ends of the straights are left alone.
  EXPECT_EQ(path.front().position, wps.front().position);
  EXPECT_EQ(path.back().position, wps.back().position);
}

TEST(FeasiblePath, KeepsSLaneAndSpeedLimitAndTurnsTheYawWithTheBend) {
  const std::vector<RouteWaypoint> wps = RightTurn(2.0);
  const std::vector<RouteWaypoint> path = FeasiblePath(wps);
  for (std::size_t k = 0; k < wps.size(); ++k) {
    EXPECT_EQ(path[k].s, wps[k].s);
    EXPECT_EQ(path[k].lane, wps[k].lane);
    EXPECT_EQ(path[k].speed_limit, wps[k].speed_limit);
  }
  // Headings still run from east to south, never turning back.
  for (std::size_t k = 1; k < path.size(); ++k) EXPECT_LE(path[k].yaw, path[k - 1].yaw + 1e-6) << k;
  EXPECT_NEAR(path.front().yaw, 0.0, 1e-9);
  EXPECT_NEAR(path.back().yaw, -0.5 * std::numbers::pi, 1e-9);
}

TEST(FeasiblePath, GentleBendsAndKinksBelowTheTriggerAreUnchanged) {
  // 10 m: wider than min_radius; 3.5 m: tighter than it, but not tighter than the trigger.
  FeasiblePathConfig config;
  config.trigger_radius = 2.8;
  for (const double radius : {10.0, 3.5}) {
    const std::vector<RouteWaypoint> wps = RightTurn(radius);
    const std::vector<RouteWaypoint> path = FeasiblePath(wps, config);
    for (std::size_t k = 0; k < wps.size(); ++k) {
      EXPECT_EQ(path[k].position, wps[k].position) << radius << " " << k;
      EXPECT_EQ(path[k].yaw, wps[k].yaw) << radius << " " << k;
    }
  }
}

TEST(FeasiblePath, TurnSideRoundsOnlyTheTurnsToThatSide) {
  const std::vector<RouteWaypoint> right = RightTurn(2.0);
  std::vector<RouteWaypoint> left = right;  // mirrored: the same corner turning left
  for (RouteWaypoint& w : left) {
    w.position.y() = -w.position.y();
    w.yaw = -w.yaw;
  }
  FeasiblePathConfig config;
  config.turn_side = -1;  // right turns only
  EXPECT_GT(MaxShift(right, FeasiblePath(right, config)), 0.3);
  EXPECT_EQ(MaxShift(left, FeasiblePath(left, config)), 0.0);
  config.turn_side = +1;
  EXPECT_EQ(MaxShift(right, FeasiblePath(right, config)), 0.0);
  EXPECT_LE(MaxCurvature(FeasiblePath(left, config)), 1.0 / config.min_radius + 1e-9);
}

TEST(FeasiblePath, TheShiftBoundHoldsWhenTheCornerCannotBeRoundedFully) {
  const std::vector<RouteWaypoint> wps = RightTurn(2.0);
  FeasiblePathConfig config;
  config.max_shift = 0.2;
  const std::vector<RouteWaypoint> path = FeasiblePath(wps, config);
  EXPECT_LE(MaxShift(wps, path), 0.2 + 1e-9);
  EXPECT_GT(MaxShift(wps, path), 0.1);  // it still used what it was given
  EXPECT_GT(MaxCurvature(path), 1.0 / config.min_radius);
}

}  // namespace
}  // namespace sd
