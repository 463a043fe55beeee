#include "core/lane_locator.hpp"

#include <algorithm>
#include <cmath>

namespace sd {

LaneLocator::LaneLocator(const RoadMap& map, double cell) : cell_(cell) {
  origin_ = map.bounds.min - Vec2(cell, cell);
  const Vec2 span = map.bounds.max - origin_ + Vec2(cell, cell);
  nx_ = std::max(1, static_cast<int>(std::ceil(span.x() / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(span.y() / cell)));
  for (const Lane& lane : map.lanes) {
    if (!lane.drivable) continue;
    for (std::size_t i = 0; i + 1 < lane.shape.size(); ++i) {
      const Vec2 a = lane.shape[i], b = lane.shape[i + 1];
      const double len = (b - a).norm();
      if (len < 1e-6) continue;
      Quad q{a, (b - a) / len, len, 0.5 * lane.width + 0.1, lane.internal};
      const int id = static_cast<int>(quads_.size());
      quads_.push_back(q);
      const double r = q.half_width;
      const Vec2 lo = a.cwiseMin(b) - Vec2(r, r) - origin_, hi = a.cwiseMax(b) + Vec2(r, r) - origin_;
      for (int cy = std::max(0, static_cast<int>(lo.y() / cell));
           cy <= std::min(ny_ - 1, static_cast<int>(hi.y() / cell)); ++cy)
        for (int cx = std::max(0, static_cast<int>(lo.x() / cell));
             cx <= std::min(nx_ - 1, static_cast<int>(hi.x() / cell)); ++cx)
          cells_[Key(cx, cy)].push_back(id);
    }
  }
  for (const Junction& j : map.junctions) {
    if (j.polygon.size() < 3 || j.type == JunctionType::Internal || j.type == JunctionType::DeadEnd) continue;
    const int id = static_cast<int>(junctions_.size());
    junctions_.push_back(j.polygon);
    const Bounds b = Bounds::Of(j.polygon);
    const Vec2 lo = b.min - origin_, hi = b.max - origin_;
    for (int cy = std::max(0, static_cast<int>(lo.y() / cell));
         cy <= std::min(ny_ - 1, static_cast<int>(hi.y() / cell)); ++cy)
      for (int cx = std::max(0, static_cast<int>(lo.x() / cell));
           cx <= std::min(nx_ - 1, static_cast<int>(hi.x() / cell)); ++cx)
        junction_cells_[Key(cx, cy)].push_back(id);
  }
}

bool LaneLocator::OnDrivableLane(const Vec2& p, double yaw) const {
  const Vec2 rel = p - origin_;
  const int cx = static_cast<int>(std::floor(rel.x() / cell_)), cy = static_cast<int>(std::floor(rel.y() / cell_));
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return false;
  const Vec2 heading(std::cos(yaw), std::sin(yaw));
  const long key = Key(cx, cy);
  if (auto it = cells_.find(key); it != cells_.end())
    for (int id : it->second) {
      const Quad& q = quads_[id];
      const Vec2 d = p - q.a;
      const double along = d.dot(q.dir);
      const double across = std::abs(d.x() * q.dir.y() - d.y() * q.dir.x());
      // Segments overlap at joints by half a width so mitred corners count as inside.
      if (along < -q.half_width || along > q.length + q.half_width || across > q.half_width) continue;
      if (q.internal || heading.dot(q.dir) > 0) return true;
    }
  if (auto it = junction_cells_.find(key); it != junction_cells_.end())
    for (int id : it->second)
      if (PointInPolygon(junctions_[id], p)) return true;
  return false;
}

}  // namespace sd
