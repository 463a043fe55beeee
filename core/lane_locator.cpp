#include "core/lane_locator.hpp"

#include <algorithm>
#include <cmath>

namespace sd {

LaneLocator::LaneLocator(const RoadMap& map, double cell)
    : quad_grid_(map.bounds, cell), junction_grid_(map.bounds, cell) {
  for (const Lane& lane : map.lanes) {
    if (!lane.drivable) continue;
    for (std::size_t i = 0; i + 1 < lane.shape.size(); ++i) {
      const Vec2 a = lane.shape[i], b = lane.shape[i + 1];
      const double len = (b - a).norm();
      if (len < 1e-6) continue;
      const Quad q{a, (b - a) / len, len, 0.5 * lane.width + 0.1, lane.internal};
      const Vec2 pad(q.half_width, q.half_width);
      quad_grid_.Add(static_cast<int>(quads_.size()), Bounds{a.cwiseMin(b) - pad, a.cwiseMax(b) + pad});
      quads_.push_back(q);
    }
  }
  for (const Junction& j : map.junctions) {
    if (j.polygon.size() < 3 || j.type == JunctionType::Internal || j.type == JunctionType::DeadEnd) continue;
    junction_grid_.Add(static_cast<int>(junctions_.size()), Bounds::Of(j.polygon));
    junctions_.push_back(j.polygon);
  }
  quad_grid_.Finalize();
  junction_grid_.Finalize();
}

bool LaneLocator::OnDrivableLane(const Vec2& p, double yaw) const {
  const Bounds at{p, p};
  int i0, i1, j0, j1;
  quad_grid_.CellRange(at, i0, i1, j0, j1);
  if (i0 > i1 || j0 > j1) return false;
  const std::int64_t cell = quad_grid_.CellId(i0, j0);
  const Vec2 heading(std::cos(yaw), std::sin(yaw));
  for (auto [it, end] = quad_grid_.Items(cell); it != end; ++it) {
    const Quad& q = quads_[static_cast<std::size_t>(*it)];
    const Vec2 d = p - q.a;
    const double along = d.dot(q.dir);
    const double across = std::abs(d.x() * q.dir.y() - d.y() * q.dir.x());
    // Segments overlap at joints by half a width so mitred corners count as inside.
    if (along < -q.half_width || along > q.length + q.half_width || across > q.half_width) continue;
    if (q.internal || heading.dot(q.dir) > 0) return true;
  }
  for (auto [it, end] = junction_grid_.Items(cell); it != end; ++it)
    if (PointInPolygon(junctions_[static_cast<std::size_t>(*it)], p)) return true;
  return false;
}

}  // namespace sd
