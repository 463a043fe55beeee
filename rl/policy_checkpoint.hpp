// Policy checkpoints: one LibTorch archive holding the network's parameters, the optimiser
// state, the training counters and RNG states, and a JSON record ("meta") of what the policy
// was trained with: its input shape, observation sources and BEV geometry, the config. Files
// are written to a temporary name and renamed, so a checkpoint is either whole or absent. A
// file that is truncated, is not a sumodrive checkpoint, or was trained for another input is
// refused with a ConfigError that says what differs; nothing is loaded half-way.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "rl/policy_network.hpp"

namespace sd {

constexpr const char* kPpoCheckpointFormat = "sumodrive-ppo";
constexpr int kPpoCheckpointVersion = 1;

struct PolicyCheckpoint {
  nlohmann::json meta;      // format, version, network, shape, observation, config, counters, rng
  torch::Tensor torch_rng;  // CPU generator state (may be undefined)
};

nlohmann::json ShapeToJson(const PolicyShape& s);
PolicyShape ShapeFromJson(const nlohmann::json& j);

void SavePolicyCheckpoint(const std::string& path, RoachPolicy& policy, torch::optim::Optimizer* optimizer,
                          const PolicyCheckpoint& ckpt);

// Reads the metadata only (and checks the format).
PolicyCheckpoint ReadCheckpointMeta(const std::string& path);

// Loads parameters (and the optimiser state when given) into `policy`, after checking that
// the checkpoint's network and shape equal `policy`'s.
PolicyCheckpoint LoadPolicyCheckpoint(const std::string& path, RoachPolicy& policy,
                                      torch::optim::Optimizer* optimizer = nullptr);

// Writes `in`'s policy and metadata without the optimiser state (a shippable model).
void ExportPolicy(const std::string& in, const std::string& out);

// Builds the policy a checkpoint describes and loads it (for evaluation).
RoachPolicy LoadPolicyForInference(const std::string& path, torch::Device device, PolicyCheckpoint* out = nullptr);

}  // namespace sd
