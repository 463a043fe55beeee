// PopulationLimit: how many background vehicles and pedestrians a network can hold, from
// its lane lengths, so that `traffic.vehicles: 2000000000` is refused at once instead of
// growing SUMO's insertion queue without end. Lengths in m.
#pragma once

#include <string>

#include "core/road_map.hpp"

namespace sd {

struct PopulationLimit {
  double drivable_length = 0;  // m, all normal (non-junction) lanes that cars may use
  double sidewalk_length = 0;  // m, normal lanes for pedestrians only
  int vehicles = 0;            // drivable_length / kVehicleSpacing
  int pedestrians = 0;         // max(kMinPedestrianCap, sidewalk_length x kPedestriansPerMeter)
};

inline constexpr double kVehicleSpacing = 7.5;       // m of lane per car: a 5 m car and its 2.5 m gap
inline constexpr double kPedestriansPerMeter = 2.0;  // generous: SUMO's striping gives fewer
inline constexpr int kMinPedestrianCap = 100;        // allowed on any net (spawning needs sidewalks)

PopulationLimit NetPopulationLimit(const RoadMap& map);

// ConfigError naming `net_file`, the key (traffic.vehicles / traffic.pedestrians) and the
// bound when the population does not fit.
void CheckPopulation(const RoadMap& map, const std::string& net_file, int vehicles, int pedestrians);

}  // namespace sd
