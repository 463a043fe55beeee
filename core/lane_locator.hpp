// LaneLocator: "is this point on a drivable lane, driving the right way?" in O(1) per
// query, from a uniform grid over the map's drivable lane segments (built once per map).
// Inside junctions (internal lanes or the junction's polygon) any heading is accepted, as
// the leaderboard's outside-lanes test does not judge junctions.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/road_map.hpp"

namespace sd {

class LaneLocator {
 public:
  explicit LaneLocator(const RoadMap& map, double cell = 10.0);
  // True when `p` lies on a drivable lane whose direction is within 90 deg of `yaw`
  // (any direction inside junctions).
  bool OnDrivableLane(const Vec2& p, double yaw) const;

 private:
  struct Quad {
    Vec2 a, dir;  // segment start and unit direction
    double length, half_width;
    bool internal;
  };
  long Key(int cx, int cy) const { return static_cast<long>(cy) * nx_ + cx; }
  std::vector<Quad> quads_;
  std::vector<Polyline> junctions_;  // polygons of junctions cars drive through
  std::unordered_map<long, std::vector<int>> junction_cells_;
  // Only occupied cells are stored, so memory follows the road length, not the map's area.
  std::unordered_map<long, std::vector<int>> cells_;
  Vec2 origin_{0, 0};
  double cell_ = 10.0;
  int nx_ = 1, ny_ = 1;
};

}  // namespace sd
