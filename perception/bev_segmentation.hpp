// BevSegmentationTask: the paper's BEV segmentation predictor (SimpleBEV-style BevNetwork) as a
// PerceptionTask: camera images of the rig -> one binary mask per class in ROACH's 192 x 192
// frame. Two variants by config: static (road, lane) and four classes (road, lane, vehicle,
// pedestrian; the current-time planes). Labels are the privileged planes (> 0). BCE with a
// positive weight per class (paper: pedestrian 15, lane 8, vehicle 5).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "perception/bev_network.hpp"
#include "perception/perception_task.hpp"

namespace sd {

struct BevTaskConfig {
  BevNetConfig net;
  std::vector<double> pos_weight;  // per class; default from the class (road 1, lane 8, vehicle 5, pedestrian 15)
  std::vector<double> threshold;   // per class: probability from which a pixel is predicted present (default 0.5)
  bool calibrate = true;           // choose each class's threshold for the best IoU on training frames
  bool augment = true;             // photometric jitter per camera image
  CameraRig rig = DefaultCameraRig();
  BevSpec bev = DefaultBevSpec();
};

// Reads `config` (keys: classes, input_width, input_height, encoder_channels, blocks_per_stage,
// coarse_channels, fine_channels, grid_rows, grid_cols, heights_m, decoder_channels, pos_weight,
// threshold, augment, cameras); unknown keys, unknown classes or a grid that is not half the
// BEV size are ConfigErrors naming `source`.
BevTaskConfig ReadBevTaskConfig(const nlohmann::json& config, const std::string& source);

// The BEV plane that labels a class (road 0, lane 2, vehicle 6, pedestrian 10).
int BevLabelPlane(const std::string& cls);

class BevSegmentationTask final : public PerceptionTask {
 public:
  explicit BevSegmentationTask(BevTaskConfig config);

  std::string model_type() const override { return "bev"; }
  std::shared_ptr<torch::nn::Module> module() override { return net_.ptr(); }
  TaskNeeds needs() const override { return {true, true}; }
  void CheckDataset(const DatasetReader& reader) const override;
  torch::Tensor Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) override;
  void ResetMetrics() override;
  void AccumulateMetrics(const Batch& batch, torch::Device device) override;
  nlohmann::json Metrics() const override;
  std::string MetricsTable() const override;
  double Score(const nlohmann::json& metrics) const override;
  bool AdoptCalibration() override;
  bool calibrates() const override { return config_.calibrate; }
  nlohmann::json ModelMeta() const override;
  void CheckCompatible(const nlohmann::json& checkpoint_meta, const std::string& checkpoint_path) const override;

  const BevTaskConfig& config() const { return config_; }
  const std::vector<std::string>& classes() const { return config_.net.classes; }
  // Throws ConfigError when `rig` (e.g. an env's cameras) is not the rig this model was trained
  // for, naming the difference; `what` says whose rig it is.
  void CheckRig(const CameraRig& rig, const std::string& what) const;
  // Run time: one image per camera (rig order, native size, RGB8 rows top to bottom) -> one
  // plane per class (bev.height x bev.width, 255 where p >= threshold, else 0). No gradients.
  void Predict(const std::vector<const std::uint8_t*>& images, std::uint8_t* planes, torch::Device device);
  // The logits of a batch (images as in Batch::rgb), for tests and evaluation.
  torch::Tensor Logits(const Batch& batch, torch::Device device, std::mt19937_64* augment_rng = nullptr);

 private:
  torch::Tensor Labels(const Batch& batch, torch::Device device) const;

  BevTaskConfig config_;
  BevNetwork net_{nullptr};
  std::vector<std::array<double, 3>> counts_;  // per class: true positives, false positives, false negatives
  // Per class, per probability bin (kBins over [0, 1]): labelled-positive and -negative pixels.
  static constexpr int kBins = 100;
  std::vector<std::vector<std::array<double, 2>>> hist_;
  std::int64_t frames_ = 0;
};

std::unique_ptr<PerceptionTask> MakeBevTask(const nlohmann::json& config, const std::string& source);

}  // namespace sd
