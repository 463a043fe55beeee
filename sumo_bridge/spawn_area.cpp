#include "sumo_bridge/spawn_area.hpp"

#include <algorithm>

#include "core/geometry.hpp"
#include "sumo_bridge/route_samples.hpp"

namespace sd {
namespace {

// True when `shape` passes within `radius` of one of `samples`.
bool NearAny(const Polyline& shape, const std::vector<Vec2>& samples, double radius) {
  if (shape.empty()) return false;
  const Bounds b = Grown(Bounds::Of(shape), radius);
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
  const Bounds reach = Grown(Bounds::Of(samples), radius);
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
