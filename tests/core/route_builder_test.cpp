// Tests for core/route_builder: dense 1 m waypoints through the junction's internal lanes,
// route length, GNSS targets (spacing, turn commands, geo), stop lines and input errors.
// Uses a tiny hand-built RoadMap (no SUMO): edge A runs east into junction J1, which leads
// straight on to B, left to C (north) and right to E (south); Ar is A's opposite.
#include "core/route_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/config_error.hpp"
#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

// gtest-only substring check (the test programs link gtest_main, not gmock).
::testing::AssertionResult HasSub(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

constexpr const char* kUtm32 = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";

using test::MakeTMap;
using test::TMap;

std::string ErrorOf(const RoadMap& map, const std::vector<std::string>& edges) {
  try {
    BuildRoute(map, edges, "r0");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RouteBuilder, WaypointsOneMetreApartWithIncreasingS) {
  const TMap t = MakeTMap();
  for (const auto& edges : {std::vector<std::string>{"A", "B"}, {"A", "C"}, {"A", "E"}}) {
    const Route r = BuildRoute(t.map, edges, "r");
    ASSERT_GE(r.waypoints.size(), 150u);
    EXPECT_DOUBLE_EQ(r.waypoints.front().s, 0.0);
    EXPECT_NEAR(r.waypoints.front().position.x(), 0.0, 1e-9);
    // The last waypoint is the route's exact end; all others are 1 m apart.
    EXPECT_DOUBLE_EQ(r.waypoints.back().s, r.length);
    EXPECT_EQ(r.waypoints.size(), static_cast<std::size_t>(std::ceil(r.length)) + 1);
    for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
      const double ds = r.waypoints[i].s - r.waypoints[i - 1].s;
      const double dp = (r.waypoints[i].position - r.waypoints[i - 1].position).norm();
      ASSERT_GT(ds, 0.0) << "s not increasing at " << i;
      if (i + 1 == r.waypoints.size()) {
        ASSERT_LE(ds, 1.0 + 1e-9);
        continue;
      }
      ASSERT_NEAR(ds, 1.0, 1e-9) << i;
      // Chords of the 5 m turning radius are a little shorter than the arc.
      ASSERT_LE(dp, 1.0 + 1e-6) << i;
      ASSERT_GE(dp, 0.95) << i;
    }
  }
}

TEST(RouteBuilder, StraightRouteLengthAndYaw) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "B"}, "straight");
  const double expected = t.map.lanes[t.a].length + t.map.lanes[t.via_straight].length + t.map.lanes[t.b].length;
  EXPECT_NEAR(expected, 200.0, 1e-9);
  EXPECT_NEAR(r.length, expected, 1e-6);
  EXPECT_EQ(r.name, "straight");
  EXPECT_EQ(r.edges, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(r.edge_indices, (std::vector<int>{0, 5}));
  for (const RouteWaypoint& w : r.waypoints) {
    EXPECT_NEAR(w.position.y(), 0.0, 1e-9);
    EXPECT_NEAR(w.yaw, 0.0, 1e-9);
  }
  EXPECT_NEAR(r.waypoints.back().position.x(), 200.0, 1e-6);
}

TEST(RouteBuilder, FollowsTheConnectionsInternalLane) {
  const TMap t = MakeTMap();
  const Route r = BuildRoute(t.map, {"A", "C"}, "left");
  EXPECT_NEAR(r.length, t.map.lanes[t.a].length + t.map.lanes[t.via_left].length + t.map.lanes[t.c].length, 1e-6);
  // Lanes in order A, the left-turn internal lane, C; never the straight or right internal lane.
  std::vector<int> order;
  for (const RouteWaypoint& w : r.waypoints) {
    ASSERT_NE(w.lane, t.via_straight);
    ASSERT_NE(w.lane, t.via_right);
    if (order.empty() || order.back() != w.lane) order.push_back(w.lane);
  }
  EXPECT_EQ(order, (std::vector<int>{t.a, t.via_left, t.c}));
  // The points on the internal lane lie on its 5 m arc (not the chord across the junction).
  int on_via = 0;
  for (const RouteWaypoint& w : r.waypoints) {
    if (w.lane != t.via_left) continue;
    ++on_via;
    EXPECT_NEAR((w.position - Vec2(95, 5)).norm(), 5.0, 0.05) << w.s;
    EXPECT_DOUBLE_EQ(w.speed_limit, 6.0);
  }
  EXPECT_GE(on_via, 6);
  EXPECT_NEAR(r.waypoints.back().position.x(), 100.0, 1e-6);
  EXPECT_NEAR(r.waypoints.back().yaw, kPi / 2, 1e-6);
  EXPECT_DOUBLE_EQ(r.waypoints.front().speed_limit, 13.89);

  const Route s = BuildRoute(t.map, {"A", "B"}, "straight");
  int on_straight_via = 0;
  for (const RouteWaypoint& w : s.waypoints) on_straight_via += w.lane == t.via_straight ? 1 : 0;
  EXPECT_GE(on_straight_via, 9);
  EXPECT_LE(on_straight_via, 11);
}

TEST(RouteBuilder, UnconnectedEdgesThrowNamingBoth) {
  const TMap t = MakeTMap();
  const std::string msg = ErrorOf(t.map, {"A", "B", "D"});
  EXPECT_TRUE(HasSub(msg, "'B'"));
  EXPECT_TRUE(HasSub(msg, "'D'"));
  EXPECT_TRUE(HasSub(msg, "do not connect"));
  EXPECT_TRUE(HasSub(msg, "inline_t.net.xml"));
  // The opposite direction is not a connection either.
  const std::string back = ErrorOf(t.map, {"A", "Ar"});
  EXPECT_TRUE(HasSub(back, "'A'"));
  EXPECT_TRUE(HasSub(back, "'Ar'"));
  EXPECT_THROW(BuildRoute(t.map, {"B", "C"}, "r"), ConfigError);
}

TEST(RouteBuilder, UnknownEdgeThrowsNamingIt) {
  const TMap t = MakeTMap();
  const std::string msg = ErrorOf(t.map, {"A", "no_such_edge"});
  EXPECT_TRUE(HasSub(msg, "no_such_edge"));
  EXPECT_THROW(BuildRoute(t.map, {}, "empty"), ConfigError);
}

TEST(RouteBuilder, RepeatedEdgeThrows) {
  const TMap t = MakeTMap();
  const std::string msg = ErrorOf(t.map, {"A", "B", "A"});
  EXPECT_TRUE(HasSub(msg, "'A'"));
  EXPECT_TRUE(HasSub(msg, "twice"));
}

TEST(RouteBuilder, ErrorNamesTheGivenSourceFile) {
  const TMap t = MakeTMap();
  try {
    BuildRoute(t.map, {"A", "zzz"}, "r7", {}, "routes.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "routes.yaml");
    EXPECT_TRUE(HasSub(std::string(e.what()), "r7"));
  }
}

TEST(RouteBuilder, GnssTargetsSpacingAndTurnCommands) {
  const TMap t = MakeTMap();
  for (const auto& [edges, turn] : {std::pair{std::vector<std::string>{"A", "C"}, RouteCommand::Left},
                                    std::pair{std::vector<std::string>{"A", "E"}, RouteCommand::Right},
                                    std::pair{std::vector<std::string>{"A", "B"}, RouteCommand::Straight}}) {
    const Route r = BuildRoute(t.map, edges, "r");
    ASSERT_GE(r.targets.size(), 3u);
    EXPECT_DOUBLE_EQ(r.targets.front().s, 0.0);
    EXPECT_NEAR((r.targets.front().position - Vec2(0, 0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(r.targets.back().s, r.length, 1e-9);
    // The last target is the geometric end of the route (the last lane's end).
    const Polyline& last = t.map.lanes[t.map.edges[r.edge_indices.back()].lanes[0]].shape;
    EXPECT_NEAR((r.targets.back().position - last.back()).norm(), 0.0, 1e-6);
    for (std::size_t i = 1; i < r.targets.size(); ++i) {
      const double gap = r.targets[i].s - r.targets[i - 1].s;
      EXPECT_GT(gap, 0.0);
      EXPECT_LE(gap, 50.0 + 1.0) << "gap before target " << i;
    }
    // A target at the junction entry (end of A, s = 95) carries the turn command.
    int at_turn = 0;
    for (const GnssTarget& g : r.targets) {
      if (g.command != turn) continue;
      ++at_turn;
      EXPECT_NEAR(g.s, 95.0, 0.5);
      EXPECT_NEAR((g.position - Vec2(95, 0)).norm(), 0.0, 0.5);
    }
    EXPECT_EQ(at_turn, 1);
    // No target carries a command of the other turns.
    for (const GnssTarget& g : r.targets)
      if (g.command != turn) {
        EXPECT_EQ(g.command, RouteCommand::LaneFollow);
      }
    // No projection: geo stays zero.
    EXPECT_DOUBLE_EQ(r.targets.front().geo.lat, 0.0);
  }
  // After the turn, a LaneFollow target at the junction exit (start of C).
  const Route left = BuildRoute(t.map, {"A", "C"}, "left");
  bool exit_target = false;
  for (const GnssTarget& g : left.targets)
    exit_target = exit_target || (g.command == RouteCommand::LaneFollow && (g.position - Vec2(100, 5)).norm() < 0.5);
  EXPECT_TRUE(exit_target);
}

TEST(RouteBuilder, SingleEdgeLongRouteTargetsEveryFiftyMetres) {
  TMap t = MakeTMap();
  // C is 100 m with no junction: targets at 0, ~50 and 100.
  const Route r = BuildRoute(t.map, {"C"}, "c");
  ASSERT_EQ(r.targets.size(), 3u);
  EXPECT_NEAR(r.targets[1].s, 50.0, 1e-6);
  EXPECT_NEAR((r.targets[1].position - Vec2(100, 55)).norm(), 0.0, 1e-6);
  RouteBuildOptions opt;
  opt.target_spacing = 20.0;
  const Route dense = BuildRoute(t.map, {"C"}, "c", opt);
  EXPECT_EQ(dense.targets.size(), 6u);
  EXPECT_TRUE(r.stops.empty());
}

TEST(RouteBuilder, GnssTargetsGetGeoWhenTheMapIsProjected) {
  TMap t = MakeTMap();
  t.map.geo.Set({-690000.0, -5334000.0}, kUtm32);
  const Route r = BuildRoute(t.map, {"A", "C"}, "left");
  for (const GnssTarget& g : r.targets) {
    EXPECT_NEAR(g.geo.lat, 48.13, 0.01);
    EXPECT_NEAR(g.geo.lon, 11.55, 0.01);
  }
  // Map origin = UTM 32N (690000, 5334000).
  EXPECT_NEAR(r.targets.front().geo.lat, 48.130869706, 1e-6);
  EXPECT_NEAR(r.targets.front().geo.lon, 11.553626688, 1e-6);
  // North-bound end is north of the start.
  EXPECT_GT(r.targets.back().geo.lat, r.targets.front().geo.lat);
}

TEST(RouteBuilder, StopsHoldTheCrossedStopLineAtTheEndOfTheFirstLane) {
  const TMap t = MakeTMap();
  const Route s = BuildRoute(t.map, {"A", "B"}, "straight");
  ASSERT_EQ(s.stops.size(), 1u);
  EXPECT_EQ(s.stops[0].stop_line, t.stop_straight);
  EXPECT_NEAR(s.stops[0].s, t.map.lanes[t.a].length, 1e-6);
  const Route l = BuildRoute(t.map, {"A", "C"}, "left");
  ASSERT_EQ(l.stops.size(), 1u);
  EXPECT_EQ(l.stops[0].stop_line, t.stop_left);
  EXPECT_NEAR(l.stops[0].s, 95.0, 1e-6);
  const Route r = BuildRoute(t.map, {"A", "E"}, "right");
  ASSERT_EQ(r.stops.size(), 1u);
  EXPECT_EQ(r.stops[0].stop_line, t.stop_right);
}

}  // namespace
}  // namespace sd
