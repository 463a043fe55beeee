// RouteTask: the paper's desired-route generator (SPEC.md "Predictors"). The road and lane
// masks (BEV planes 0 and 2) go through a conv encoder to a grid of tokens with self-attention;
// the next 5 target waypoints (ego frame, x forward / y left, m) go through an MLP to 5 tokens;
// the BEV tokens attend to them (cross-attention), and a U-Net decoder with the encoder's skips
// gives one logit plane of the route channel at the model's geometry (RouteBevSpec: 192 px at
// 5 px/m by default, or e.g. 96 px at 2.5 px/m). Model type "route".
// Training on a finer dataset (192 px at 5 px/m, 96 px model) downsamples the road, lane and
// route planes by OrPool (route_resample.hpp): a model pixel is set when any of its k x k
// dataset pixels is. At run time the observation may be another integer factor finer or coarser
// over the same metres (RouteResample); anything else is refused.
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
#include "perception/route_resample.hpp"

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

// The one input preprocessing of training and inference: road and lane planes (size x size
// uint8, > 0 = present) of `batch` samples, sample b's planes at road + b * sample_stride and
// lane + b * sample_stride, to a (batch, 2, size, size) float tensor of 0/1 on `device`.
torch::Tensor RouteInputPlanes(const std::uint8_t* road, const std::uint8_t* lane, std::int64_t sample_stride,
                               int batch, int size, torch::Device device);

class RouteNetImpl;

class RouteTask : public PerceptionTask {
 public:
  RouteTask(RouteConfig config, std::string source);
  ~RouteTask() override;

  std::string model_type() const override { return "route"; }
  std::shared_ptr<torch::nn::Module> module() override;
  TaskNeeds needs() const override { return {true, false}; }
  // Refuses a dataset without the road, route and lane planes, or whose BEV is not the model's
  // geometry or an integer factor finer over the same metres (naming model.bev_size); records
  // the dataset's side for the downsampling.
  void CheckDataset(const DatasetReader& reader) const override;

  torch::Tensor Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) override;

  void ResetMetrics() override;
  void AccumulateMetrics(const Batch& batch, torch::Device device) override;
  nlohmann::json Metrics() const override;
  std::string MetricsTable() const override;
  double Score(const nlohmann::json& metrics) const override;

  // {"config": RouteConfigJson, "bev": {"height", "width", "pixels_per_meter"}} (the model's geometry).
  nlohmann::json ModelMeta() const override;
  void CheckCompatible(const nlohmann::json& checkpoint_meta, const std::string& checkpoint_path) const override;

  // Route logits (N, 1, S, S) of RouteInputPlanes' planes (N, 2, S, S) and the targets (N, 5, 2)
  // in m, ego frame; S = config().bev_size; both on the module's device. Train or eval mode as
  // set by the caller.
  torch::Tensor Forward(const torch::Tensor& planes, const torch::Tensor& targets_m);

  // Run time: the observation's BEV geometry the planes of Predict/PredictBatch have (default:
  // the model's own). ConfigError naming `key` when the model's channel cannot be resampled to it.
  void UseObservation(const BevSpec& obs, const std::string& key);
  int observation_size() const { return resample_.obs_size; }  // px, side of Predict's planes

  // Run time (the drop-in route channel): road and lane planes (observation_size() squared,
  // uint8, > 0 present), the next 5 targets (5x2 float, m, ego frame x forward y left) ->
  // route_out (observation_size() squared): 255 where p >= threshold, else 0. Eval mode, no
  // gradients; the module must be on `device`.
  void Predict(const std::uint8_t* road, const std::uint8_t* lane, const float* targets_ego, std::uint8_t* route_out,
               torch::Device device);
  // As Predict for many requests in one forward pass (inference mode), request k's inputs at
  // road[k], lane[k], targets[k] and its output at route[k].
  void PredictBatch(const std::vector<const std::uint8_t*>& road, const std::vector<const std::uint8_t*>& lane,
                    const std::vector<const float*>& targets, const std::vector<std::uint8_t*>& route,
                    torch::Device device);

  const RouteConfig& config() const { return config_; }

 private:
  // Planes, targets and labels of a batch on `device` at the model's size (labels: (N, 1, S, S)
  // float 0/1), OrPool-ed from the dataset's side.
  void BatchTensors(const Batch& batch, torch::Device device, torch::Tensor& planes, torch::Tensor& targets,
                    torch::Tensor& labels) const;
  // Planes (N, 2, obs) and targets (N, 5, 2) -> the route mask (N, obs, obs) uint8 255/0 on the CPU.
  torch::Tensor PredictMask(const torch::Tensor& planes, const torch::Tensor& targets);

  RouteConfig config_;
  std::string source_;
  std::shared_ptr<RouteNetImpl> net_;
  RouteResample resample_;
  mutable int data_size_ = 0;  // px, side of the dataset's BEV (CheckDataset); 0 = the model's
  MaskCounts counts_;
  std::int64_t frames_ = 0;
};

// Builds a RouteTask from its config object (`source` names the file, for messages).
std::unique_ptr<PerceptionTask> MakeRouteTask(const nlohmann::json& config, const std::string& source);

}  // namespace sd
