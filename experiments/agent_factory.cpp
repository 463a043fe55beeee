#include "experiments/agent_factory.hpp"

#include "core/config_error.hpp"
#include "rl/autopilot.hpp"
#include "rl/ppo_agent.hpp"

namespace sd {

std::unique_ptr<Agent> MakeAgent(const std::string& spec, ExperimentConfig& config) {
  if (spec == "autopilot") return std::make_unique<Autopilot>(config.autopilot);
  if (spec.rfind("ppo:", 0) == 0) {
    const std::string path = spec.substr(4);
    if (path.empty()) throw ConfigError("", "--agent", "ppo: needs a checkpoint path", "e.g. --agent ppo:experiments/models/agent_ppo.pt");
    auto agent = std::make_unique<PpoAgent>(path, /*threads=*/1);  // batch size 1: threads do not pay
    ApplyCheckpointObservation(agent->meta(), config.env);
    return agent;
  }
  throw ConfigError("", "--agent", "unknown agent '" + spec + "'", "use autopilot or ppo:CHECKPOINT");
}

}  // namespace sd
