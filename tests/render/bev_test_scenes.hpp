// Tiny inline scenes for the render tests and the BEV benchmark: straight roads, a grid
// network of any size, worlds with actors and signal states.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"
#include "core/world_state.hpp"

namespace sd::test {

inline int AddLane(RoadMap& map, Polyline shape, double width = 3.2, bool drivable = true) {
  Lane lane;
  lane.id = "l" + std::to_string(map.lanes.size());
  lane.shape = std::move(shape);
  lane.width = width;
  lane.drivable = drivable;
  lane.length = 0;
  for (std::size_t k = 1; k < lane.shape.size(); ++k) lane.length += (lane.shape[k] - lane.shape[k - 1]).norm();
  map.lanes.push_back(lane);
  return static_cast<int>(map.lanes.size()) - 1;
}

inline void AddMarking(RoadMap& map, Polyline line, MarkingType type) {
  LaneMarking m;
  m.line = std::move(line);
  m.type = type;
  map.markings.push_back(m);
}

// A stop line across the end of `lane` (lane shape runs in the driving direction).
inline int AddStopLine(RoadMap& map, int lane, LinkControl control) {
  const Lane& ln = map.lanes[lane];
  const Vec2 a = ln.shape[ln.shape.size() - 2], b = ln.shape.back();
  const Vec2 f = (b - a).normalized();
  const Vec2 l(-f.y(), f.x());
  StopLine sl;
  sl.from_lane = lane;
  sl.control = control;
  sl.left = b + 0.5 * ln.width * l;
  sl.right = b - 0.5 * ln.width * l;
  sl.heading = std::atan2(f.y(), f.x());
  map.stop_lines.push_back(sl);
  return static_cast<int>(map.stop_lines.size()) - 1;
}

// One two-lane road along +x from x0 to x1 at y = 0 (lane 0 eastbound at y = -1.6, lane 1
// westbound at y = +1.6), centre marking solid, edge markings broken.
inline RoadMap StraightRoad(double x0 = -200, double x1 = 200) {
  RoadMap map;
  AddLane(map, {Vec2(x0, -1.6), Vec2(x1, -1.6)});
  AddLane(map, {Vec2(x1, 1.6), Vec2(x0, 1.6)});
  AddMarking(map, {Vec2(x0, 0), Vec2(x1, 0)}, MarkingType::Solid);
  AddMarking(map, {Vec2(x0, -3.2), Vec2(x1, -3.2)}, MarkingType::Broken);
  return map;
}

// A grid of two-way roads every `spacing` m covering width x height metres, one lane per
// direction and block (SUMO-like lane lengths), a centre marking per block.
inline RoadMap GridNetwork(double width, double height, double spacing) {
  RoadMap map;
  const int nx = static_cast<int>(width / spacing), ny = static_cast<int>(height / spacing);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double y = j * spacing, xa = i * spacing + 6, xb = (i + 1) * spacing - 6;
      AddLane(map, {Vec2(xa, y - 1.6), Vec2(xb, y - 1.6)});
      AddLane(map, {Vec2(xb, y + 1.6), Vec2(xa, y + 1.6)});
      AddMarking(map, {Vec2(xa, y), Vec2(xb, y)}, MarkingType::Solid);
    }
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = i * spacing, ya = j * spacing + 6, yb = (j + 1) * spacing - 6;
      AddLane(map, {Vec2(x + 1.6, ya), Vec2(x + 1.6, yb)});
      AddLane(map, {Vec2(x - 1.6, yb), Vec2(x - 1.6, ya)});
      AddMarking(map, {Vec2(x, ya), Vec2(x, yb)}, MarkingType::Broken);
    }
  // Junction squares as internal drivable lanes.
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = i * spacing, y = j * spacing;
      const int k = AddLane(map, {Vec2(x - 6, y), Vec2(x + 6, y)}, 12.0);
      map.lanes[k].internal = true;
    }
  return map;
}

inline Actor MakeActor(int uid, ActorKind kind, Vec2 c, double yaw, double length, double width) {
  Actor a;
  a.uid = uid;
  a.kind = kind;
  a.center = c;
  a.yaw = yaw;
  a.length = length;
  a.width = width;
  return a;
}

// A straight route of 1 m waypoints from `from` along `yaw`.
inline Route StraightRoute(Vec2 from, double yaw, int n) {
  Route r;
  const Vec2 f(std::cos(yaw), std::sin(yaw));
  for (int k = 0; k < n; ++k) {
    RouteWaypoint w;
    w.position = from + k * f;
    w.yaw = yaw;
    w.s = k;
    r.waypoints.push_back(w);
  }
  r.length = n - 1;
  return r;
}

}  // namespace sd::test
