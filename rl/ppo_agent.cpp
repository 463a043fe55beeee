#include "rl/ppo_agent.hpp"

#include <torch/torch.h>

#include <map>
#include <optional>

#include "core/channel_key.hpp"
#include "core/config_error.hpp"
#include "rl/policy_checkpoint.hpp"

namespace sd {

struct PpoAgent::Impl {
  RoachPolicy policy{nullptr};
  PolicyCheckpoint ckpt;
};

PpoAgent::PpoAgent(const std::string& checkpoint, int threads) : impl_(std::make_unique<Impl>()), path_(checkpoint) {
  at::set_num_threads(threads);
  impl_->policy = LoadPolicyForInference(checkpoint, torch::kCPU, &impl_->ckpt);
}

PpoAgent::~PpoAgent() = default;

const nlohmann::json& PpoAgent::meta() const { return impl_->ckpt.meta; }

std::array<double, 2> PpoAgent::Act(const DrivingEnv& env) {
  const Observation& obs = env.observation();
  const PolicyShape& shape = impl_->policy->shape();
  if (obs.channels != shape.channels || obs.height != shape.height || obs.width != shape.width ||
      static_cast<int>(obs.measurements.size()) != shape.measurements)
    throw ConfigError(path_, "checkpoint shape",
                      "was trained for " + shape.Describe() + ", the env gives " + std::to_string(obs.channels) + "x" +
                          std::to_string(obs.height) + "x" + std::to_string(obs.width) + " BEV, " +
                          std::to_string(obs.measurements.size()) + " measurements",
                      "evaluate with the observation settings stored in the checkpoint");
  return PolicyModeAction(impl_->policy, obs);
}

namespace {

nlohmann::json SourcesToJson(const ObservationConfig& o) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, source] : o.sources) j[ChannelKeyName(key)] = SourceKindName(source);
  return j;
}

std::map<ChannelKey, SourceKind> SourcesFromJson(const nlohmann::json& j) {
  std::map<ChannelKey, SourceKind> out;
  for (const auto& [name, value] : j.items()) {
    const std::optional<ChannelKey> key = ParseChannelKey(name);
    const std::optional<SourceKind> source = ParseSourceKind(value.get<std::string>());
    if (!key || !source || !SourceAllowed(*key, *source))
      throw ConfigError("checkpoint", "observation.sources." + name,
                        "unknown channel or source '" + value.get<std::string>() + "'",
                        "a checkpoint written by another sumodrive version? retrain it");
    out[*key] = *source;
  }
  return out;
}

}  // namespace

nlohmann::json ObservationMeta(const EnvConfig& env) {
  return {{"sources", SourcesToJson(env.observation)},
          {"previous_action", env.observation.previous_action},
          {"bev",
           {{"width", env.bev.width},
            {"height", env.bev.height},
            {"pixels_per_meter", env.bev.pixels_per_meter},
            {"ego_col", env.bev.ego_col},
            {"ego_from_bottom", env.bev.ego_from_bottom},
            {"route_width_px", env.bev.route_width_px},
            {"stop_line_width_px", env.bev.stop_line_width_px},
            {"marking_width_px", env.bev.marking_width_px}}}};
}

void ApplyCheckpointObservation(const nlohmann::json& meta, EnvConfig& env) {
  if (!meta.contains("observation")) return;
  const nlohmann::json& o = meta.at("observation");
  env.observation.sources = SourcesFromJson(o.at("sources"));
  env.observation.previous_action = o.value("previous_action", true);  // older checkpoints: ROACH's
  const nlohmann::json& b = o.at("bev");
  env.bev.width = b.at("width").get<int>();
  env.bev.height = b.at("height").get<int>();
  env.bev.pixels_per_meter = b.at("pixels_per_meter").get<double>();
  env.bev.ego_col = b.at("ego_col").get<int>();
  env.bev.ego_from_bottom = b.at("ego_from_bottom").get<int>();
  env.bev.route_width_px = b.at("route_width_px").get<int>();
  env.bev.stop_line_width_px = b.at("stop_line_width_px").get<int>();
  env.bev.marking_width_px = b.at("marking_width_px").get<int>();
  env.observation.height = env.bev.height;
  env.observation.width = env.bev.width;
}

}  // namespace sd
