// TownModel: everything derived from one road network that does not change while it drives:
// the RoadMap and its lane index (LaneLocator). Built once per network file and shared
// read-only (std::shared_ptr<const TownModel>) by the traffic backend, the monitors, the
// reward, the BEV, the cameras and the autopilot of every env in the process that drives
// that town (sumo_bridge's LoadTown reads a net at most once while any env holds it).
#pragma once

#include <string>

#include "core/lane_locator.hpp"
#include "core/road_map.hpp"

namespace sd {

struct TownModel {
  // Indexes `map`; `source` says where it was read from (a .net.xml path, or "" when built).
  explicit TownModel(RoadMap map, std::string source = "");

  const RoadMap map;
  const LaneLocator lanes;  // drivable-lane queries over `map`
  const std::string source;
};

}  // namespace sd
