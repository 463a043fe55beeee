#include "core/route_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace sd {

void RouteTracker::Reset(const Route& route, const Pose2& ego) {
  route_ = &route;
  p_ = {};
  // Global search once at the start.
  double best = 1e18;
  for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
    const double d = (route.waypoints[i].position - ego.position()).squaredNorm();
    if (d < best) {
      best = d;
      p_.index = static_cast<int>(i);
    }
  }
  p_.passed = p_.index;
  Update(ego);
}

const RouteProgress& RouteTracker::Update(const Pose2& ego) {
  const auto& w = route_->waypoints;
  const int n = static_cast<int>(w.size());
  const int lo = std::max(0, p_.index - window_back_), hi = std::min(n - 1, p_.index + window_ahead_);
  double best = 1e18;
  int best_i = p_.index;
  for (int i = lo; i <= hi; ++i) {
    const double d = (w[i].position - ego.position()).squaredNorm();
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  p_.index = best_i;
  // Project onto the segment around the nearest waypoint.
  const int a = std::max(0, best_i - 1), b = std::min(n - 1, best_i + 1);
  Polyline local;
  for (int i = a; i <= b; ++i) local.push_back(w[i].position);
  if (local.size() >= 2) {
    const PolylineProjection proj = ProjectOntoPolyline(local, ego.position());
    p_.s = w[a].s + proj.s;
    p_.lateral = proj.lateral;  // + = the ego is left of the route
  } else {
    p_.s = w[best_i].s;
    p_.lateral = std::sqrt(best);
  }
  p_.heading_error = WrapAngle(ego.yaw - w[best_i].yaw);
  if (std::sqrt(best) < pass_radius_) p_.passed = std::max(p_.passed, best_i);
  p_.completion = route_->length > 0 ? w[p_.passed].s / route_->length : 1.0;
  p_.distance_to_goal = (w.back().position - ego.position()).norm();
  return p_;
}

}  // namespace sd
