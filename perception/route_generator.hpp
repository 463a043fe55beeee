// RouteTask: the paper's desired-route generator (SPEC.md "Predictors"). The road and lane
// masks (BEV planes 0 and 2) go through a conv encoder to a grid of tokens with self-attention;
// the next 5 target waypoints (ego frame, x forward / y left, m) go through an MLP to 5 tokens;
// the BEV tokens attend to them (cross-attention), and a U-Net decoder with the encoder's skips
// gives one logit plane of the route channel (192x192, BevSpec's geometry). Model type "route".
// Its config is in route_generator_config.hpp, its network in route_generator_network.hpp; here
// the task: inputs, loss and augmentation, metrics, checkpoint record and run-time prediction.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "perception/perception_task.hpp"
#include "perception/route_generator_config.hpp"

namespace sd {

// Pixel counts of a thresholded route mask against its label.
struct MaskCounts {
  std::int64_t tp = 0, fp = 0, fn = 0;
  double iou() const;        // tp / (tp + fp + fn); 1 when both masks are empty
  double precision() const;  // tp / (tp + fp); 1 when nothing is predicted
  double recall() const;     // tp / (tp + fn); 1 when the label is empty
  MaskCounts& operator+=(const MaskCounts& o);
};
// `predicted` and `label`: boolean (or 0/1) tensors of the same shape.
MaskCounts CountMaskOverlap(const torch::Tensor& predicted, const torch::Tensor& label);

// The one input preprocessing of training and inference: road and lane planes (uint8, > 0 =
// present) of `batch` samples, sample b's planes at road + b * sample_stride and
// lane + b * sample_stride, to a (batch, 2, 192, 192) float tensor of 0/1 on `device`.
torch::Tensor RouteInputPlanes(const std::uint8_t* road, const std::uint8_t* lane, std::int64_t sample_stride,
                               int batch, torch::Device device);

class RouteNetImpl;

class RouteTask : public PerceptionTask {
 public:
  RouteTask(RouteConfig config, std::string source);
  ~RouteTask() override;

  std::string model_type() const override { return "route"; }
  std::shared_ptr<torch::nn::Module> module() override;
  TaskNeeds needs() const override { return {true, false}; }
  void CheckDataset(const DatasetReader& reader) const override;

  torch::Tensor Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) override;

  void ResetMetrics() override;
  void AccumulateMetrics(const Batch& batch, torch::Device device) override;
  nlohmann::json Metrics() const override;
  std::string MetricsTable() const override;
  double Score(const nlohmann::json& metrics) const override;

  nlohmann::json ModelMeta() const override;
  void CheckCompatible(const nlohmann::json& checkpoint_meta, const std::string& checkpoint_path) const override;

  // Route logits (N, 1, 192, 192) of RouteInputPlanes' planes (N, 2, 192, 192) and the targets
  // (N, 5, 2) in m, ego frame; both on the module's device. Train or eval mode as set by the caller.
  torch::Tensor Forward(const torch::Tensor& planes, const torch::Tensor& targets_m);

  // Run time (the drop-in route channel): road and lane planes (192x192 uint8, > 0 present),
  // the next 5 targets (5x2 float, m, ego frame x forward y left) -> route_out (192x192):
  // 255 where p >= threshold, else 0. Eval mode, no gradients; the module must be on `device`.
  void Predict(const std::uint8_t* road, const std::uint8_t* lane, const float* targets_ego, std::uint8_t* route_out,
               torch::Device device);

  const RouteConfig& config() const { return config_; }

 private:
  // Planes, targets and labels of a batch on `device` (labels: (N, 1, 192, 192) float 0/1).
  void BatchTensors(const Batch& batch, torch::Device device, torch::Tensor& planes, torch::Tensor& targets,
                    torch::Tensor& labels) const;

  RouteConfig config_;
  std::string source_;
  std::shared_ptr<RouteNetImpl> net_;
  MaskCounts counts_;
  std::int64_t frames_ = 0;
};

// Builds a RouteTask from its config object (`source` names the file, for messages).
std::unique_ptr<PerceptionTask> MakeRouteTask(const nlohmann::json& config, const std::string& source);

}  // namespace sd
