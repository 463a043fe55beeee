// The agent a command line names: `autopilot` (the rule-based expert with the config's
// autopilot settings) or `ppo:CHECKPOINT` (a trained policy; the env then takes the
// observation settings stored in the checkpoint, so the policy sees what it learnt on).
#pragma once

#include <memory>
#include <string>

#include "experiments/experiment_config.hpp"
#include "rl/agent.hpp"

namespace sd {

// Call before constructing the env: may change `config.env`'s observation settings.
std::unique_ptr<Agent> MakeAgent(const std::string& spec, ExperimentConfig& config);

}  // namespace sd
