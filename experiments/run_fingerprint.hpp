// RunFingerprint: what makes the episodes of two `batch` invocations belong to one run: the
// config as read (a hash of its YAML as canonical JSON, with the resolved network path), the
// agent (its --agent spec and, for ppo:CKPT, a hash of the checkpoint's bytes) and the program
// version. summary.json records it; --resume into a folder made with another one exits 2
// saying what differs, instead of relabelling the old episodes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/experiment_config.hpp"

namespace sd {

// {"config": hex, "agent": spec, "agent_hash": hex or "", "version": "..."}
nlohmann::json RunFingerprint(const ExperimentConfig& config, const std::string& agent);

// "" when `recorded` and `now` describe the same run, else what differs, e.g.
// "config (hash 1f.. in the folder, 9a.. now)".
std::string FingerprintDifference(const nlohmann::json& recorded, const nlohmann::json& now);

// FNV-1a, 64 bit, as 16 hex digits: stable across builds and machines (std::hash is not).
std::string StableHash(const std::string& bytes);

}  // namespace sd
