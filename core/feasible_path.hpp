// A route's centreline made drivable by a car with a bounded turning circle.
//
// SUMO's junction shapes are drawn for vehicles without a turning circle: town02's right
// turns bend at about 2 m radius, while a car with a 2.7 m wheelbase and 35 degree wheels turns
// no tighter than 3.9 m (rear axle). Tracking such a corner, the car runs wide onto the
// other lane. FeasiblePath rounds every corner tighter than `trigger_radius` to `min_radius`
// by diffusing its bend
// along the waypoints around it (Laplacian smoothing with the far ends held), so the car starts
// turning earlier and cuts inside, as a driver does, by at most `max_shift`.
//
// Positions are in the map frame (m), yaw in radians; s, lane and speed limit are kept, so the
// result indexes like the route it came from.
#pragma once

#include <vector>

#include "core/route.hpp"

namespace sd {

struct FeasiblePathConfig {
  double min_radius = 4.6;  // m, the tightest bend left in the path
  // m: only bends tighter than this are rounded (at most min_radius; a smaller value leaves
  // alone the kinks of junction shapes that a car's steering smooths by itself)
  double trigger_radius = 4.6;
  // Which turns are rounded: -1 right turns only (right-hand traffic: rounding a left turn
  // would move the car towards the oncoming lanes), +1 left turns only, 0 both.
  int turn_side = 0;
  double max_shift = 1.5;  // m, the farthest a waypoint moves from the centreline
  double margin = 8.0;     // m of route before and after a tight bend that may move too
  int max_iterations = 400;
};

// The curvature (1/m, + = left) of the circle through waypoints k - 2, k and k + 2.
double PathCurvature(const std::vector<RouteWaypoint>& wps, int k);

// A copy of `wps` with each bend tighter than config.trigger_radius rounded (see above).
std::vector<RouteWaypoint> FeasiblePath(const std::vector<RouteWaypoint>& wps, const FeasiblePathConfig& config = {});

}  // namespace sd
