// Perception checkpoints: one LibTorch archive per model holding its parameters and buffers
// (float32, or float16 for a shipped model), optionally the optimiser state, and a JSON record
// ("meta"): the format, the model type, the task's ModelMeta() (its config and, for camera
// models, the camera rig) and the training counters. Written to a temporary name and renamed.
// Loading checks the format, the model type and the task's compatibility, and copies every
// tensor by name after checking its shape, so a mismatched file is refused with a message that
// names the difference and nothing is loaded half-way.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "perception/perception_task.hpp"

namespace sd {

constexpr const char* kPerceptionCheckpointFormat = "sumodrive-perception";
constexpr int kPerceptionCheckpointVersion = 1;

// `training`: counters and state of the trainer (step, epoch, ...), stored as meta.training.
// half: store floating-point tensors as float16 (about half the size; loaded back as float32).
void SavePerceptionCheckpoint(const std::string& path, PerceptionTask& task, torch::optim::Optimizer* optimizer,
                              const nlohmann::json& training, bool half = false);

// The meta record alone (checks that the file is a sumodrive perception checkpoint).
nlohmann::json ReadPerceptionMeta(const std::string& path);

// Loads into `task`'s module (and the optimiser when given and stored) after checking the model
// type and task.CheckCompatible(meta.model). Returns the meta record.
nlohmann::json LoadPerceptionCheckpoint(const std::string& path, PerceptionTask& task,
                                        torch::optim::Optimizer* optimizer = nullptr);

// Builds the task a checkpoint describes (from its stored config) and loads it, in eval mode
// on `device`. `expected_type` ("bev", "route", "stop"; empty = any) refuses other models.
std::unique_ptr<PerceptionTask> LoadPerceptionModel(const std::string& path, const std::string& expected_type,
                                                    torch::Device device = torch::kCPU);

// Copies the tensors of `path` whose names and shapes match into `task`'s module (a warm start
// across model variants); returns (copied, the module's total).
std::pair<int, int> LoadMatchingTensors(const std::string& path, PerceptionTask& task);

// Re-writes `in` without optimiser state, in float16 when `half` (a shippable model).
void ExportPerceptionModel(const std::string& in, const std::string& out, bool half);

}  // namespace sd
