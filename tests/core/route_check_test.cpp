// RouteCheck on hand-built maps: the T junction of the core tests (with a turnaround link
// added) and a three-lane approach whose left lane alone turns left.
#include "core/route_check.hpp"

#include <gtest/gtest.h>

#include "t_junction_map.hpp"

namespace sd {
namespace {

using test::AddEdge;
using test::Link;
using test::MakeTMap;

// The T map with a turnaround link A -> Ar (their lanes 3.2 m apart: a 1.6 m turning radius).
test::TMap TWithTurnaround() {
  test::TMap t = MakeTMap();
  const int via = AddEdge(t.map, ":J1_3", EdgeKind::Internal, -1, -1, test::Arc({95, 1.6}, 1.6, -kPi / 2, kPi / 2));
  Link(t.map, t.a, t.ar, via, TurnDir::UTurn, LinkControl::Signal, -1);
  t.map.BuildIndex();
  return t;
}

TEST(RouteCheck, DrivableRouteHasNoDefect) {
  test::TMap t = MakeTMap();
  t.map.BuildIndex();
  EXPECT_FALSE(CheckRoute(t.map, {"A", "B"}).has_value());
  EXPECT_FALSE(CheckRoute(t.map, {"A", "C"}).has_value());
}

TEST(RouteCheck, TurnaroundIsRefusedNamingTheLink) {
  const test::TMap t = TWithTurnaround();
  const auto d = CheckRoute(t.map, {"A", "Ar"});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, RouteDefectKind::Turnaround);
  EXPECT_EQ(d->where, "A_0 -> Ar_0");
  EXPECT_NE(d->hint.find("allow_turnarounds"), std::string::npos) << d->hint;
}

TEST(RouteCheck, AllowedTurnaroundStillNeedsTheTurningCircle) {
  const test::TMap t = TWithTurnaround();
  RouteCheckOptions o;
  o.allow_turnarounds = true;
  o.min_turn_radius = MinTurnRadius(2.7, 0.61);  // the default sedan: 3.9 m
  const auto d = CheckRoute(t.map, {"A", "Ar"}, o);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, RouteDefectKind::Turnaround);
  EXPECT_NE(d->problem.find("1.6 m"), std::string::npos) << d->problem;
  o.min_turn_radius = 1.5;  // a vehicle that fits the 1.6 m circle
  EXPECT_FALSE(CheckRoute(t.map, {"A", "Ar"}, o).has_value());
}

TEST(RouteCheck, MinTurnRadiusFollowsTheSteeringLimit) {
  EXPECT_NEAR(MinTurnRadius(2.7, 0.61), 2.7 / std::tan(0.61), 1e-12);
  EXPECT_GT(MinTurnRadius(2.7, 0.3), MinTurnRadius(2.7, 0.61));
}

TEST(RouteCheck, EdgeWithoutCarLaneIsRefused) {
  test::TMap t = MakeTMap();
  t.map.lanes[t.b].drivable = false;  // e.g. a footway
  t.map.BuildIndex();
  const auto d = CheckRoute(t.map, {"A", "B"});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, RouteDefectKind::NoCarLane);
  EXPECT_EQ(d->where, "B");
}

TEST(RouteCheck, InternalLaneCarsMayNotUseIsRefusedNamingIt) {
  test::TMap t = MakeTMap();
  t.map.lanes[t.via_left].drivable = false;  // e.g. a bus-only link
  t.map.BuildIndex();
  const auto d = CheckRoute(t.map, {"A", "C"});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, RouteDefectKind::NotConnected);
  EXPECT_EQ(d->where, "A_0 -> C_0");
  EXPECT_NE(d->problem.find(":J1_1_0"), std::string::npos) << d->problem;
}

TEST(RouteCheck, UnconnectedAndUnknownEdgesAreRefused) {
  test::TMap t = MakeTMap();
  t.map.BuildIndex();
  EXPECT_EQ(CheckRoute(t.map, {"A", "D"})->kind, RouteDefectKind::NotConnected);
  EXPECT_EQ(CheckRoute(t.map, {"A", "nowhere"})->kind, RouteDefectKind::UnknownEdge);
}

// S (one lane) enters P on its right lane; only P's third lane links to L.
RoadMap ThreeLaneApproach(double p_length) {
  RoadMap m;
  m.source_file = "inline_lanes.net.xml";
  const int s = AddEdge(m, "S", EdgeKind::Normal, 0, 1, {{-50, 0}, {0, 0}});
  const int p0 = AddEdge(m, "P", EdgeKind::Normal, 1, 2, {{0, 0}, {p_length, 0}});
  for (int k = 1; k < 3; ++k) {  // P's lanes 1 and 2, to the left of lane 0
    Lane l = m.lanes[p0];
    l.id = "P_" + std::to_string(k);
    l.index_in_edge = k;
    l.shape = {{0, 3.2 * k}, {p_length, 3.2 * k}};
    m.edges[l.edge].lanes.push_back(static_cast<int>(m.lanes.size()));
    m.lanes.push_back(l);
  }
  const int p2 = m.edges[1].lanes[2];
  const int l = AddEdge(m, "L", EdgeKind::Normal, 2, 3, {{p_length + 5, 10}, {p_length + 5, 100}});
  Link(m, s, p0, -1, TurnDir::Straight, LinkControl::Priority, -1);
  Link(m, p2, l, -1, TurnDir::Left, LinkControl::Priority, -1);
  m.BuildIndex();
  return m;
}

TEST(RouteCheck, LaneChangesMustFitTheEdge) {
  const RoadMap short_p = ThreeLaneApproach(30);  // room for one 20 m lane change, two needed
  const auto d = CheckRoute(short_p, {"S", "P", "L"});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, RouteDefectKind::LaneChange);
  EXPECT_EQ(d->where, "P");
  EXPECT_NE(d->problem.find("2 lane change(s)"), std::string::npos) << d->problem;
  EXPECT_FALSE(CheckRoute(ThreeLaneApproach(45), {"S", "P", "L"}).has_value());
  // The first edge's lane is the ego's choice: starting on P needs no change.
  EXPECT_FALSE(CheckRoute(short_p, {"P", "L"}).has_value());
}

TEST(RouteCheck, TallyCountsByKind) {
  RouteCheckTally tally;
  tally.Add({RouteDefectKind::Turnaround, "a", "p", "h"});
  tally.Add({RouteDefectKind::Turnaround, "b", "p", "h"});
  tally.Add({RouteDefectKind::LaneChange, "c", "p", "h"});
  EXPECT_EQ(tally.total(), 3);
  EXPECT_EQ(tally.skipped.at("turnaround"), 2);
  EXPECT_EQ(tally.skipped.at("lane_change"), 1);
  EXPECT_EQ(tally.examples.front(), "a: p");
}

}  // namespace
}  // namespace sd
