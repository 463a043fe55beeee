// RouteBuilder: turns an edge sequence into a lane-level Route over the RoadMap: picks
// the lanes (fewest lane changes, each edge-to-edge step through a real connection),
// follows the junction's internal lanes, resamples to dense 1 m waypoints, and places
// sparse GNSS targets every ~50 m and at every turn. Throws ConfigError when two
// consecutive edges are not connected for cars.
#pragma once

#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/route.hpp"

namespace sd {

struct RouteBuildOptions {
  double waypoint_spacing = 1.0;  // m
  double target_spacing = 50.0;   // m between GNSS targets on straight stretches
  double lane_change_min = 20.0;  // m of edge needed to blend one lane change
};

Route BuildRoute(const RoadMap& map, const std::vector<std::string>& edge_ids, const std::string& name,
                 const RouteBuildOptions& options = {}, const std::string& source = "");

}  // namespace sd
