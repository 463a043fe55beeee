// BatchScene: what a `batch` run evaluates on, built once from the config file and the
// --agent spec: the config (with the leaderboard's terminations), the agent, the env and the
// planned routes. The batch process builds one to refuse bad input (exit 2) before any
// episode starts; each episode worker builds its own, the same because it is a pure function
// of the config file and the agent.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "experiments/experiment_config.hpp"
#include "rl/agent.hpp"
#include "rl/driving_env.hpp"

namespace sd {

struct BatchScene {
  ExperimentConfig config;  // as read, then adjusted by the agent (MakeAgent) and the monitors
  std::unique_ptr<Agent> agent;
  std::unique_ptr<DrivingEnv> env;
  std::vector<Route> routes;
};

// ConfigError naming the file and key on bad input (config, agent, network, routes).
std::unique_ptr<BatchScene> MakeBatchScene(const std::string& config_file, const std::string& agent);

}  // namespace sd
