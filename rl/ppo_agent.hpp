// PpoAgent: a trained ROACH policy driving from the env's observation (BEV + measurements)
// with its deterministic action (the Beta mode, SPEC.md "Action"). Torch stays out of this
// header so the batch runner can use it without LibTorch's compile cost.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "rl/agent.hpp"
#include "rl/driving_env.hpp"

namespace sd {

class PpoAgent final : public Agent {
 public:
  // Loads `checkpoint` (a ConfigError names what is wrong with it). `threads` LibTorch threads.
  explicit PpoAgent(const std::string& checkpoint, int threads = 1);
  ~PpoAgent() override;
  void Reset(std::uint64_t seed) override {}
  std::array<double, 2> Act(const DrivingEnv& env) override;
  const nlohmann::json& meta() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

// The observation settings a checkpoint was trained with, applied to `env` (sources, BEV
// size and resolution) so a policy sees what it learnt on; the scenario stays the config's.
void ApplyCheckpointObservation(const nlohmann::json& meta, EnvConfig& env);
// The same settings written into a checkpoint's meta.
nlohmann::json ObservationMeta(const EnvConfig& env);

}  // namespace sd
