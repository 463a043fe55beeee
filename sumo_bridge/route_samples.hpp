// Points along an episode's route for "is it near the route" tests (which background edges to
// spawn on: spawn_area.hpp; which traffic lights to read: sumo_backend.ipp), and the box that
// holds everything within a radius of them. Map frame, metres.
#pragma once

#include <vector>

#include "core/geometry.hpp"
#include "core/route.hpp"

namespace sd {

// The route's waypoints every 10 (about 10 m apart) and its last one; empty for an empty route.
inline std::vector<Vec2> RouteSamples(const Route& route) {
  std::vector<Vec2> samples;
  for (std::size_t k = 0; k < route.waypoints.size(); k += 10) samples.push_back(route.waypoints[k].position);
  if (!route.waypoints.empty()) samples.push_back(route.waypoints.back().position);
  return samples;
}

// `b` grown by `radius` on every side.
inline Bounds Grown(Bounds b, double radius) {
  b.min -= Vec2(radius, radius);
  b.max += Vec2(radius, radius);
  return b;
}

}  // namespace sd
