#include "core/crossing_overlap.hpp"

#include <cmath>

namespace sd {
namespace {

bool OverlapsCrossing(const Crossing& c, const OrientedBox& box) {
  for (std::size_t i = 0; i + 1 < c.shape.size(); ++i) {
    const Vec2 d = c.shape[i + 1] - c.shape[i];
    const double len = d.norm();
    if (len < 1e-6) continue;
    const OrientedBox seg{0.5 * (c.shape[i] + c.shape[i + 1]), std::atan2(d.y(), d.x()), 0.5 * len, 0.5 * c.width};
    if (BoxesOverlap(seg, box)) return true;
  }
  return false;
}

}  // namespace

int OverlappedCrossing(const RoadMap& map, const OrientedBox& box) {
  const double reach = box.half_length + box.half_width;
  for (std::size_t i = 0; i < map.crossings.size(); ++i) {
    const Crossing& c = map.crossings[i];
    if (c.shape.size() < 2) continue;
    Bounds b = Bounds::Of(c.shape);
    b.min -= Vec2(reach + c.width, reach + c.width);
    b.max += Vec2(reach + c.width, reach + c.width);
    if (!b.Contains(box.center)) continue;
    if (OverlapsCrossing(c, box)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace sd
