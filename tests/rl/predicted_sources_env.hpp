// What the predicted-source tests (predicted_sources_test.cpp) and their per-tick cost bench
// (tests/bench/env_bench.cpp) share: the env they drive (town01 over libtraci, 10 vehicles and
// 10 pedestrians, noisy sensors, low-detail cameras; the models are the caller's) and untrained
// perception checkpoints written on the fly (the shipped models may not exist).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "perception/perception_checkpoint.hpp"
#include "perception/perception_task.hpp"
#include "perception/perception_task_factory.hpp"
#include "rl/driving_env.hpp"
#include "tests/rl/town01_env.hpp"

namespace sd::test {

// Writes an untrained `type` task built from `config` to dir/name; returns its path.
inline std::string SaveUntrainedCheckpoint(const std::filesystem::path& dir, const std::string& name,
                                           const std::string& type, const nlohmann::json& config) {
  auto task = MakePerceptionTask(type, config, "predicted_sources_test");
  if (type == "bev") {
    // Zero-mean output weights and a small negative bias: the untrained masks then vary
    // across the plane instead of being all 255 (the head's input is a ReLU's output).
    torch::NoGradGuard no_grad;
    for (auto& p : task->module()->named_parameters()) {
      if (p.key() == "head.weight") p.value().normal_(0.0, 1.0);
      if (p.key() == "head.bias") p.value().fill_(-0.1);
    }
  }
  const std::string path = (dir / name).string();
  SavePerceptionCheckpoint(path, *task, nullptr, nlohmann::json::object());
  return path;
}

// Town01 over libtraci with noisy GNSS, compass, gyro and speedometer; `cameras` turns on the
// low-detail camera rig. No perception model is set.
inline EnvConfig PredictedSourcesEnvConfig(bool cameras) {
  EnvConfig c;
  c.net_file = kTown01Net;
  c.traffic.backend = "libtraci";
  c.traffic.vehicles = 10;
  c.traffic.pedestrians = 10;
  c.noise.gnss_position_std = 0.3;
  c.noise.compass_std = 0.01;
  c.noise.gyro_std = 0.005;
  c.noise.speed_std = 0.05;
  c.cameras.enabled = cameras;
  c.cameras.detail = DetailLevel::Low;
  return c;
}

}  // namespace sd::test
