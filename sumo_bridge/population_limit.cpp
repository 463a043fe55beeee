#include "sumo_bridge/population_limit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/config_error.hpp"

namespace sd {

PopulationLimit NetPopulationLimit(const RoadMap& map) {
  PopulationLimit p;
  for (const Lane& lane : map.lanes) {
    if (lane.internal) continue;
    if (lane.drivable) p.drivable_length += lane.length;
    if (lane.pedestrian && !lane.drivable) p.sidewalk_length += lane.length;
  }
  p.vehicles = static_cast<int>(std::floor(p.drivable_length / kVehicleSpacing));
  p.pedestrians = std::max(kMinPedestrianCap, static_cast<int>(std::floor(p.sidewalk_length * kPedestriansPerMeter)));
  return p;
}

void CheckPopulation(const RoadMap& map, const std::string& net_file, int vehicles, int pedestrians) {
  const PopulationLimit p = NetPopulationLimit(map);
  char buf[200];
  if (vehicles > p.vehicles) {
    std::snprintf(buf, sizeof buf,
                  "%d vehicles do not fit: the net's %.0f m of drivable lanes hold at most %d (%.1f m each)", vehicles,
                  p.drivable_length, p.vehicles, kVehicleSpacing);
    throw ConfigError(net_file, "traffic.vehicles", buf, "ask for at most " + std::to_string(p.vehicles));
  }
  if (pedestrians > p.pedestrians) {
    std::snprintf(buf, sizeof buf, "%d pedestrians do not fit: the net's %.0f m of sidewalks hold at most %d",
                  pedestrians, p.sidewalk_length, p.pedestrians);
    throw ConfigError(net_file, "traffic.pedestrians", buf, "ask for at most " + std::to_string(p.pedestrians));
  }
}

}  // namespace sd
