// Tests for core/route_builder: dense 1 m waypoints through the junction's internal lanes,
// route length, GNSS targets (spacing, turn commands, geo), stop lines and input errors.
// Uses a tiny hand-built RoadMap (no SUMO): edge A runs east into junction J1, which leads
// straight on to B, left to C (north) and right to E (south); Ar is A's opposite.
#include "core/route_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/config_error.hpp"

namespace sd {
namespace {

// gtest-only substring check (the test programs link gtest_main, not gmock).
::testing::AssertionResult HasSub(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

constexpr const char* kUtm32 = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";

Polyline Arc(Vec2 centre, double r, double a0, double a1, int n = 9) {
  Polyline p;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    p.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  return p;
}

struct TMap {
  RoadMap map;
  int a = -1, ar = -1, b = -1, c = -1, e = -1, d = -1;  // lanes
  int via_straight = -1, via_left = -1, via_right = -1;  // internal lanes
  int stop_straight = -1, stop_left = -1, stop_right = -1;
};

int AddEdge(RoadMap& m, const std::string& id, EdgeKind kind, int from, int to, Polyline shape,
            double speed = 13.89) {
  Edge e;
  e.id = id;
  e.kind = kind;
  e.from_junction = from;
  e.to_junction = to;
  Lane l;
  l.id = id + "_0";
  l.edge = static_cast<int>(m.edges.size());
  l.shape = std::move(shape);
  l.length = PolylineLength(l.shape);
  l.speed_limit = speed;
  l.drivable = true;
  l.internal = kind == EdgeKind::Internal;
  e.lanes.push_back(static_cast<int>(m.lanes.size()));
  e.length = l.length;
  m.lanes.push_back(std::move(l));
  m.edges.push_back(std::move(e));
  return m.edges.back().lanes.front();
}

int AddStopLine(RoadMap& m, int from, int to, int via, LinkControl control, int link) {
  StopLine sl;
  sl.from_lane = from;
  sl.to_lane = to;
  sl.via_lane = via;
  sl.control = control;
  if (control == LinkControl::Signal) { sl.tls = 0; sl.link_index = link; }
  const Lane& lane = m.lanes[from];
  const Vec2 end = lane.shape.back(), dir = (end - lane.shape[lane.shape.size() - 2]).normalized();
  const Vec2 left(-dir.y(), dir.x());
  sl.left = end + left * (0.5 * lane.width);
  sl.right = end - left * (0.5 * lane.width);
  sl.heading = std::atan2(dir.y(), dir.x());
  m.stop_lines.push_back(sl);
  return static_cast<int>(m.stop_lines.size()) - 1;
}

void Link(RoadMap& m, int from, int to, int via, TurnDir dir, LinkControl control, int stop) {
  Connection c;
  c.to_lane = to;
  c.via_lane = via;
  c.control = control;
  c.dir = dir;
  c.stop_line = stop;
  m.lanes[from].out.push_back(c);
  if (via >= 0) {
    Connection vc;
    vc.to_lane = to;
    vc.control = control;
    vc.dir = dir;
    m.lanes[via].out.push_back(vc);
  }
}

TMap MakeTMap(bool with_geo = false) {
  TMap t;
  RoadMap& m = t.map;
  m.source_file = "inline_t.net.xml";
  m.junctions = {{"J0", JunctionType::DeadEnd, {0, 0}, {}},
                 {"J1", JunctionType::TrafficLight, {100, 0}, {{95, -5}, {105, -5}, {105, 5}, {95, 5}}},
                 {"J2", JunctionType::DeadEnd, {200, 0}, {}},
                 {"J3", JunctionType::DeadEnd, {100, 105}, {}},
                 {"J4", JunctionType::DeadEnd, {100, -105}, {}}};
  t.a = AddEdge(m, "A", EdgeKind::Normal, 0, 1, {{0, 0}, {50, 0}, {95, 0}});
  t.ar = AddEdge(m, "Ar", EdgeKind::Normal, 1, 0, {{95, 3.2}, {0, 3.2}});
  t.via_straight = AddEdge(m, ":J1_0", EdgeKind::Internal, -1, -1, {{95, 0}, {105, 0}}, 8.0);
  t.via_left = AddEdge(m, ":J1_1", EdgeKind::Internal, -1, -1, Arc({95, 5}, 5, -kPi / 2, 0), 6.0);
  t.via_right = AddEdge(m, ":J1_2", EdgeKind::Internal, -1, -1, Arc({95, -5}, 5, kPi / 2, 0), 5.0);
  t.b = AddEdge(m, "B", EdgeKind::Normal, 1, 2, {{105, 0}, {200, 0}});
  t.c = AddEdge(m, "C", EdgeKind::Normal, 1, 3, {{100, 5}, {100, 105}});
  t.e = AddEdge(m, "E", EdgeKind::Normal, 1, 4, {{100, -5}, {100, -105}});
  t.d = AddEdge(m, "D", EdgeKind::Normal, 2, 3, {{210, 10}, {210, 100}});  // joined to nothing
  m.edges[0].opposite = 1;
  m.edges[1].opposite = 0;
  TrafficLight tl;
  tl.id = "J1";
  tl.phases.push_back({30, 30, 30, "GGG"});
  tl.num_links = 3;
  m.traffic_lights.push_back(tl);
  t.stop_straight = AddStopLine(m, t.a, t.b, t.via_straight, LinkControl::Signal, 0);
  t.stop_left = AddStopLine(m, t.a, t.c, t.via_left, LinkControl::Signal, 1);
  t.stop_right = AddStopLine(m, t.a, t.e, t.via_right, LinkControl::Signal, 2);
  Link(m, t.a, t.b, t.via_straight, TurnDir::Straight, LinkControl::Signal, t.stop_straight);
  Link(m, t.a, t.c, t.via_left, TurnDir::Left, LinkControl::Signal, t.stop_left);
  Link(m, t.a, t.e, t.via_right, TurnDir::Right, LinkControl::Signal, t.stop_right);
  if (with_geo) m.geo.Set({-690000.0, -5334000.0}, kUtm32);
  m.bounds = Bounds::Of(m.lanes.front().shape);
  for (const Lane& l : m.lanes)
    for (const Vec2& p : l.shape) m.bounds.Extend(p);
  m.BuildIndex();
  return t;
}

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
    EXPECT_NEAR(r.waypoints.back().s, r.length, 1.0);
    EXPECT_EQ(r.waypoints.size(), static_cast<std::size_t>(std::floor(r.length)) + 1);
    for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
      const double ds = r.waypoints[i].s - r.waypoints[i - 1].s;
      const double dp = (r.waypoints[i].position - r.waypoints[i - 1].position).norm();
      ASSERT_GT(ds, 0.0) << "s not increasing at " << i;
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
  const double expected = t.map.lanes[t.a].length + t.map.lanes[t.via_straight].length +
                          t.map.lanes[t.b].length;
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
  EXPECT_NEAR(r.length,
              t.map.lanes[t.a].length + t.map.lanes[t.via_left].length + t.map.lanes[t.c].length, 1e-6);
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
  for (const auto& [edges, turn] :
       {std::pair{std::vector<std::string>{"A", "C"}, RouteCommand::Left},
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
    exit_target = exit_target || (g.command == RouteCommand::LaneFollow &&
                                  (g.position - Vec2(100, 5)).norm() < 0.5);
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
  const TMap t = MakeTMap(/*with_geo=*/true);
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
