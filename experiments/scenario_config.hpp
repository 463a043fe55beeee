// The user's own SUMO scenario as the background: `scenario.sumocfg: FILE` (its net, route
// files, additional files and begin time), `traffic.route_files`, `traffic.additional_files`
// (added to the scenario's) and `scenario.begin` (s, overrides the file's). The scenario's
// demand and programmes then run with the ego injected; our random spawner is off unless
// `traffic.vehicles` / `traffic.pedestrians` ask for it.
#pragma once

#include <string>

#include "core/traffic_sim.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {

class YamlReader;

// Reads the keys above into c.sumocfg and c.env.traffic; returns the .sumocfg's net-file
// (absolute) or "". ConfigError naming the config or the .sumocfg and the key.
std::string ReadScenarioFiles(YamlReader& y, ExperimentConfig& c);

// After ReadTraffic: with a scenario's demand, no random background unless the config asks.
void ScenarioTrafficDefaults(YamlReader& y, TrafficConfig& t);

}  // namespace sd
