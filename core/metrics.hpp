// CARLA leaderboard 1.0 scoring of one route: DS = RC x IS, with IS the product of one
// penalty factor per infraction (SPEC.md). Aggregates are plain means over routes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/infraction.hpp"

namespace sd {

struct PenaltyFactors {
  double collision_pedestrian = 0.50;
  double collision_vehicle = 0.60;
  double collision_layout = 0.65;
  double red_light = 0.70;
  double stop_sign = 0.80;
};

struct RouteScore {
  double route_completion = 0;             // [0, 1]
  double infraction_score = 1;             // [0, 1]
  double driving_score = 0;                // RC x IS
  std::map<std::string, int> infractions;  // counts per EventName
};

// `route_completion` in [0,1]; `outside_fraction` = fraction of the route length driven
// outside lanes (0..1), multiplies IS by (1 - fraction).
RouteScore ScoreRoute(const EventList& events, double route_completion, double outside_fraction,
                      const PenaltyFactors& factors = {});

struct MeanStd {
  double mean = 0, std = 0;
};
// Mean over all values and std (population) over per-group means, as the contract says.
MeanStd MeanOverAllStdOverGroups(const std::vector<double>& values, const std::vector<int>& group);

}  // namespace sd
