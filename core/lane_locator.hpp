// LaneLocator: "is this point on a drivable lane, driving the right way?" in O(1) per
// query, from a TileGrid over the map's drivable lane segments (built once per map, held by
// the TownModel).
// Inside junctions (internal lanes or the junction's polygon) any heading is accepted, as
// the leaderboard's outside-lanes test does not judge junctions.
#pragma once

#include <vector>

#include "core/road_map.hpp"
#include "core/tile_grid.hpp"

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
  std::vector<Quad> quads_;
  std::vector<Polyline> junctions_;  // polygons of junctions cars drive through
  TileGrid quad_grid_, junction_grid_;
};

}  // namespace sd
