// RouteTracker: where the ego is along its route: the nearest dense waypoint (searched in
// a window ahead, so progress is monotonic and loops cannot jump), the furthest waypoint
// passed (route completion), lateral and heading errors.
#pragma once

#include "core/route.hpp"

namespace sd {

struct RouteProgress {
  int index = 0;                // nearest waypoint now
  int passed = 0;               // furthest waypoint passed so far (never decreases)
  double s = 0;                 // arc length of the ego's projection, m
  double lateral = 0;           // signed distance to the route, m (+ = ego left of the route)
  double heading_error = 0;     // ego yaw minus route yaw, rad, wrapped
  double completion = 0;        // waypoints[passed].s / length, [0, 1]
  double distance_to_goal = 0;  // m, straight line from the ego to the last waypoint
  double distance() const { return lateral < 0 ? -lateral : lateral; }  // m to the route
};

class RouteTracker {
 public:
  void Reset(const Route& route, const Pose2& ego);
  const RouteProgress& Update(const Pose2& ego);
  const RouteProgress& progress() const { return p_; }

 private:
  const Route* route_ = nullptr;
  RouteProgress p_;
  double pass_radius_ = 4.0;                 // m: a waypoint counts as passed only when this close
  int window_back_ = 3, window_ahead_ = 40;  // waypoints searched around the last index
};

}  // namespace sd
