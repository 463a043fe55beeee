// Route sets: the routes an experiment drives. Read from a town's routes.yaml (data, not
// code: id, split, edges) or planned at random with SUMO's router (count, length range,
// seed), then built into lane-level Routes. Every route is checked against the ego's geometry
// first (core/route_check.hpp: U-turns, vehicle class, lane changes): a given route that fails
// is a ConfigError naming the route and the edge or link; a random one is skipped and counted.
#pragma once

#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/route_check.hpp"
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

// The route check's options for `config`: its allow_turnarounds key and the ego's turning radius.
RouteCheckOptions RouteCheckOf(const ExperimentConfig& config);

// The experiment's routes, built on `sim`'s map (random ones use its router). Random routes the
// check turned down are counted into `tally` when given.
std::vector<Route> PlanRoutes(const ExperimentConfig& config, TrafficSim& sim, RouteCheckTally* tally = nullptr);

// Random drivable routes of [min, max] m without repeated edges, deterministic in seed; routes
// that fail `check` are skipped and counted into `tally` when given.
std::vector<Route> RandomRoutes(TrafficSim& sim, int count, double min_length, double max_length, int seed,
                                const std::string& prefix, const RouteCheckOptions& check = {},
                                RouteCheckTally* tally = nullptr);

// One line on stderr for the skipped random routes (none when the tally is empty).
void ReportRouteSkips(const RouteCheckTally& tally);

}  // namespace sd
