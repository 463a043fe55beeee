// Route sets: the routes an experiment drives. Read from a town's routes.yaml (data, not
// code: id, split, edges) or planned at random with SUMO's router (count, length range,
// seed), then built into lane-level Routes. Bad routes are ConfigErrors naming the route.
#pragma once

#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/traffic_sim.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {

struct RouteSpec {
  std::string id, split;
  std::vector<std::string> edges;
};

std::vector<RouteSpec> ReadRouteFile(const std::string& file);

// The routes file the config names (else the town's routes.yaml) and the routes of it that the
// config selects: the listed ids, else the split. Not for random routes.
std::string RouteFileOf(const ExperimentConfig& config);
std::vector<RouteSpec> SelectedRouteSpecs(const ExperimentConfig& config);

// The experiment's routes, built on `sim`'s map (random ones use its router).
std::vector<Route> PlanRoutes(const ExperimentConfig& config, TrafficSim& sim);

// Random drivable routes of [min, max] m without repeated edges, deterministic in seed.
std::vector<Route> RandomRoutes(TrafficSim& sim, int count, double min_length, double max_length, int seed,
                                const std::string& prefix);

}  // namespace sd
