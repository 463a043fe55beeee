// Tests for core/lane_locator: on a lane in its direction, off the road, wrong way, and any
// heading inside junctions (internal lanes and junction polygons). Tiny hand-built T map:
// A east 0..95 m into J1 (square 95..105 x -5..5), B east, C north, E south, Ar west.
#include "core/lane_locator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

using test::MakeTMap;
using test::TMap;

TEST(LaneLocator, OnTheLaneInItsDirection) {
  const TMap t = MakeTMap();
  const LaneLocator loc(t.map);
  EXPECT_TRUE(loc.OnDrivableLane({50, 0}, 0.0));
  EXPECT_TRUE(loc.OnDrivableLane({50, 1.5}, 0.3));        // near the left edge, slightly turned
  EXPECT_TRUE(loc.OnDrivableLane({20, -1.5}, -1.2));      // within 90 deg of the lane direction
  EXPECT_TRUE(loc.OnDrivableLane({150, 0}, 0.0));         // B
  EXPECT_TRUE(loc.OnDrivableLane({100, 60}, kPi / 2));    // C runs north
  EXPECT_TRUE(loc.OnDrivableLane({100, -60}, -kPi / 2));  // E runs south
  EXPECT_TRUE(loc.OnDrivableLane({50, 3.2}, kPi));        // Ar runs west
}

TEST(LaneLocator, OffTheRoad) {
  const TMap t = MakeTMap();
  const LaneLocator loc(t.map);
  EXPECT_FALSE(loc.OnDrivableLane({50, -5}, 0.0));
  EXPECT_FALSE(loc.OnDrivableLane({50, -2.2}, 0.0));  // just beyond the right edge
  EXPECT_FALSE(loc.OnDrivableLane({50, 8}, 0.0));
  EXPECT_FALSE(loc.OnDrivableLane({150, 20}, 0.0));
  EXPECT_FALSE(loc.OnDrivableLane({-1000, -1000}, 0.0));  // outside the map's grid
  EXPECT_FALSE(loc.OnDrivableLane({1e6, 50}, 0.0));
}

TEST(LaneLocator, WrongWayIsNotOnALane) {
  const TMap t = MakeTMap();
  const LaneLocator loc(t.map);
  EXPECT_FALSE(loc.OnDrivableLane({50, 0}, kPi));         // against A
  EXPECT_FALSE(loc.OnDrivableLane({50, 0}, 0.6 * kPi));   // more than 90 deg off
  EXPECT_FALSE(loc.OnDrivableLane({50, 3.2}, 0.0));       // against Ar
  EXPECT_FALSE(loc.OnDrivableLane({150, 0}, kPi));        // against B (one-way)
  EXPECT_FALSE(loc.OnDrivableLane({100, 60}, -kPi / 2));  // against C
}

TEST(LaneLocator, InsideJunctionInternalLanesAnyHeading) {
  TMap t = MakeTMap();
  t.map.junctions[1].polygon.clear();  // judge the internal lanes alone
  const LaneLocator loc(t.map);
  for (double yaw : {0.0, kPi / 2, kPi, -kPi / 2, 2.5}) {
    EXPECT_TRUE(loc.OnDrivableLane({100, 0}, yaw)) << yaw;      // straight internal lane
    EXPECT_TRUE(loc.OnDrivableLane({99.3, 3.2}, yaw)) << yaw;   // on the left-turn arc
    EXPECT_TRUE(loc.OnDrivableLane({99.3, -3.2}, yaw)) << yaw;  // on the right-turn arc
  }
  // In the junction square but on no lane: off without the polygon.
  EXPECT_FALSE(loc.OnDrivableLane({103.5, -4.5}, 0.0));
}

TEST(LaneLocator, InsideTheJunctionPolygonAnyHeading) {
  TMap t = MakeTMap();
  const LaneLocator with_polygon(t.map);
  for (double yaw : {0.0, kPi, -kPi / 2}) EXPECT_TRUE(with_polygon.OnDrivableLane({103.5, -4.5}, yaw)) << yaw;
  EXPECT_FALSE(with_polygon.OnDrivableLane({106, -4.5}, kPi));  // just outside the polygon
  // Dead-end polygons are not junctions cars drive through.
  t.map.junctions[1].type = JunctionType::DeadEnd;
  const LaneLocator dead_end(t.map);
  EXPECT_FALSE(dead_end.OnDrivableLane({103.5, -4.5}, 0.0));
}

TEST(LaneLocator, PedestrianOnlyLanesAreNotDrivable) {
  TMap t = MakeTMap();
  t.map.lanes[t.ar].drivable = false;  // say Ar were a sidewalk
  t.map.lanes[t.ar].pedestrian = true;
  const LaneLocator loc(t.map);
  EXPECT_FALSE(loc.OnDrivableLane({50, 3.2}, kPi));
  EXPECT_TRUE(loc.OnDrivableLane({50, 0}, 0.0));
}

TEST(LaneLocator, CellSizeDoesNotChangeTheAnswer) {
  const TMap t = MakeTMap();
  const LaneLocator coarse(t.map, 50.0), fine(t.map, 2.0);
  for (double x = -5; x <= 205; x += 1.7)
    for (double y = -8; y <= 8; y += 0.9)
      for (double yaw : {0.0, kPi}) {
        ASSERT_EQ(coarse.OnDrivableLane({x, y}, yaw), fine.OnDrivableLane({x, y}, yaw))
            << x << "," << y << " yaw " << yaw;
      }
}

}  // namespace
}  // namespace sd
