#include "experiments/agent_factory.hpp"

#include "core/config_error.hpp"
#include "rl/autopilot.hpp"
#include "rl/ppo_agent.hpp"

namespace sd {
namespace {

std::string Shape(ChannelKey key, SourceKind source) {
  return std::string(SourceKindName(source)) + " (" + std::to_string(SourcePlanes(key, source)) + " planes, " +
         std::to_string(SourceMeasurements(source)) + " extra measurements)";
}

// The config's own observation sources replace the checkpoint's where they give the policy
// the same input shape (one plane set for another); any other swap is refused by key.
void SwapInGivenSources(ExperimentConfig& config, const std::string& checkpoint) {
  ObservationConfig& o = config.env.observation;
  for (const auto& [key, want] : config.observation_given) {
    const SourceKind had = o.source(key);
    if (SourcePlanes(key, want) != SourcePlanes(key, had) || SourceMeasurements(want) != SourceMeasurements(had))
      throw ConfigError(
          config.file, std::string("observation.") + ChannelKeyName(key),
          Shape(key, want) + " cannot replace the " + Shape(key, had) + " that " + checkpoint + " was trained with",
          "give a source of the same shape, or train a policy for this observation");
    o.sources[key] = want;
  }
}

}  // namespace

std::unique_ptr<Agent> MakeAgent(const std::string& spec, ExperimentConfig& config) {
  if (spec == "autopilot") return std::make_unique<Autopilot>(config.autopilot);
  if (spec.rfind("ppo:", 0) == 0) {
    const std::string path = spec.substr(4);
    if (path.empty())
      throw ConfigError("", "--agent", "ppo: needs a checkpoint path",
                        "e.g. --agent ppo:experiments/models/agent_ppo.pt");
    auto agent = std::make_unique<PpoAgent>(path, /*threads=*/1);  // batch size 1: threads do not pay
    ApplyCheckpointObservation(agent->meta(), config.env);
    SwapInGivenSources(config, path);
    return agent;
  }
  throw ConfigError("", "--agent", "unknown agent '" + spec + "'", "use autopilot or ppo:CHECKPOINT");
}

}  // namespace sd
