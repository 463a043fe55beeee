// The Python package's view of an experiment config: the YAML file with the caller's
// overrides merged in (keyword arguments of sumodrive.make, as a YAML/JSON mapping), read by
// the same reader as `sumodrive batch`, so an unknown key or a bad value is the same
// ConfigError naming the file and the key.
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"

namespace sd::python {

// `overrides` is a YAML mapping ("" or "{}" for none) merged over the file's (nested
// mappings merge, anything else replaces). ConfigError for a missing file, bad YAML or any
// key that no part of the config read.
ExperimentConfig LoadConfigWithOverrides(const std::string& file, const std::string& overrides);

// The env of `config` with `termination` "training" (ROACH's, the config's default) or
// "leaderboard" (batch's); ConfigError for anything else.
EnvConfig EnvConfigFor(const ExperimentConfig& config, const std::string& termination);

// The ids of the routes PlanRoutes builds for `config`, in its order, without a simulator.
std::vector<std::string> RouteIds(const ExperimentConfig& config);

}  // namespace sd::python
