// Route: the ego's planned path. Dense lane-level waypoints 1 m apart (what the BEV route
// channel, the monitors and the autopilot follow) plus sparse GNSS targets every ~50 m and
// at every turn (the leaderboard's global plan). Built from an edge sequence by RouteBuilder.
#pragma once

#include <string>
#include <vector>

#include "core/geo_reference.hpp"
#include "core/geometry.hpp"
#include "core/road_map.hpp"

namespace sd {

struct RouteWaypoint {
  Vec2 position{0, 0};         // m, map frame, lane centreline
  double yaw = 0;              // rad, direction of travel
  double s = 0;                // arc length from the route start, m
  int lane = -1;               // lane (normal or internal) the point lies on
  double speed_limit = 13.89;  // m/s of that lane
};

// High-level command of a GNSS target, as in CARLA's RoadOption.
enum class RouteCommand : std::uint8_t { LaneFollow, Left, Right, Straight };

struct GnssTarget {
  Vec2 position{0, 0};  // m, map frame
  LatLon geo;           // degrees (zero when the map has no projection)
  double s = 0;         // arc length along the route, m
  RouteCommand command = RouteCommand::LaneFollow;
};

// A stop line the route passes over, in order.
struct RouteStop {
  int stop_line = -1;  // index into RoadMap::stop_lines
  double s = 0;        // arc length of the stop line along the route, m
};

struct Route {
  std::string name;                // e.g. "town01_test_00"
  std::vector<std::string> edges;  // SUMO edge ids, driving order (what SUMO is given)
  std::vector<int> edge_indices;   // the same as RoadMap edge indices
  std::vector<RouteWaypoint> waypoints;
  std::vector<GnssTarget> targets;
  std::vector<RouteStop> stops;
  double length = 0;  // m
};

}  // namespace sd
