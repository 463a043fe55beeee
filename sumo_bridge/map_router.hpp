// Fastest drivable routes on our own RoadMap, for FindRoute while SUMO holds only a cut net
// (net_crop.hpp) or none yet: route planning on a city-sized net then never makes SUMO load the
// whole of it. Travel time at each edge's speed limit, no traffic, like SUMO's findRoute for a
// passenger car; ties may break differently from SUMO's, so it is used only where nets are cut.
#pragma once

#include <string>
#include <vector>

#include "core/road_map.hpp"

namespace sd {

class MapRouter {
 public:
  explicit MapRouter(const RoadMap& map);

  // Edge ids from `from` to `to` (both included; just `from` when equal), empty when either is
  // unknown or not drivable, or `to` cannot be reached.
  std::vector<std::string> Route(const std::string& from, const std::string& to) const;

 private:
  const RoadMap& map_;
  std::vector<std::vector<int>> next_;  // per edge: the normal edges a car may enter from it
  std::vector<double> seconds_;  // per edge: its length over its fastest drivable lane's limit (<0: not drivable)
};

}  // namespace sd
