#include "sumo_bridge/spawn_area.hpp"

#include <algorithm>

#include "core/geometry.hpp"

namespace sd {
namespace {

// The route every ~10 m (and its last waypoint), m, map frame.
std::vector<Vec2> RouteSamples(const Route& route) {
  std::vector<Vec2> samples;
  for (std::size_t k = 0; k < route.waypoints.size(); k += 10) samples.push_back(route.waypoints[k].position);
  if (!route.waypoints.empty()) samples.push_back(route.waypoints.back().position);
  return samples;
}

// True when `shape` passes within `radius` of one of `samples`.
bool NearAny(const Polyline& shape, const std::vector<Vec2>& samples, double radius) {
  if (shape.empty()) return false;
  Bounds b = Bounds::Of(shape);
  b.min -= Vec2(radius, radius);
  b.max += Vec2(radius, radius);
  for (const Vec2& p : samples) {
    if (!b.Contains(p)) continue;
    const double d = shape.size() < 2 ? (shape.front() - p).norm() : ProjectOntoPolyline(shape, p).distance();
    if (d <= radius) return true;
  }
  return false;
}

}  // namespace

std::vector<int> EdgesNearRoute(const RoadMap& map, const std::vector<int>& pool, const Route& route, double radius) {
  if (radius <= 0 || route.waypoints.empty()) return pool;
  const std::vector<Vec2> samples = RouteSamples(route);
  Bounds reach = Bounds::Of(samples);
  reach.min -= Vec2(radius, radius);
  reach.max += Vec2(radius, radius);
  std::vector<int> near;
  for (int e : pool) {
    const Edge& edge = map.edges[e];
    if (edge.lanes.empty()) continue;
    const Polyline& shape = map.lanes[edge.lanes.front()].shape;
    if (shape.empty() || !reach.Intersects(Bounds::Of(shape))) continue;
    if (NearAny(shape, samples, radius)) near.push_back(e);
  }
  return near.size() < 2 ? pool : near;
}

}  // namespace sd
