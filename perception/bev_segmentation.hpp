// BevSegmentationTask: the paper's BEV segmentation predictor (SimpleBEV-style BevNetwork) as a
// PerceptionTask: camera images of the rig -> one binary mask per class in ROACH's frame at
// the model's geometry (model.bev_size px at model.bev_pixels_per_meter; default 192 at 5 px/m,
// the CPU expert's 96 at 2.5 px/m covers the same 38.4 m). Trained on a dataset's BEV at that
// geometry or an integer multiple of it covering the same metres, the labels downsampled exactly
// (bev_resample: lane any of the cell's pixels, area classes at least half). Two variants by config: static (road,
// lane) and four classes (road, lane, vehicle, pedestrian; the current-time planes). Labels are the privileged planes
// (> 0). BCE with a positive weight per class (paper: pedestrian 15, lane 8, vehicle 5).
#pragma once

#include <array>
#include <memory>
#include <optional>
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
// threshold, augment, cameras, bev_size, bev_pixels_per_meter); unknown keys, unknown classes or
// a grid that is not a quarter of the BEV size are ConfigErrors naming `source`.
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
  // The geometry Predict and Masks write (an env's BEV): the model's own until set. Throws
  // std::invalid_argument when `out` covers another area than the model's (SameBevCoverage).
  void SetOutputGeometry(const BevSpec& out);
  const BevSpec& output_geometry() const { return output_ ? *output_ : config_.bev; }
  // Run time, batched: rgb uint8 (N * cameras, h, w, 3), camera-major per sample, native size ->
  // uint8 (N, classes, out.height, out.width) on the CPU: 255 where p >= threshold at the model's
  // geometry, else 0, resampled (nearest) to output_geometry(). In inference mode.
  torch::Tensor Masks(const torch::Tensor& rgb, torch::Device device);
  // Run time: one image per camera (rig order, native size, RGB8 rows top to bottom) -> one
  // plane per class (output_geometry(), as Masks).
  void Predict(const std::vector<const std::uint8_t*>& images, std::uint8_t* planes, torch::Device device);
  // The logits of a batch (images as in Batch::rgb), for tests and evaluation.
  torch::Tensor Logits(const Batch& batch, torch::Device device, std::mt19937_64* augment_rng = nullptr);

 private:
  torch::Tensor Labels(const Batch& batch, torch::Device device) const;

  BevTaskConfig config_;
  std::optional<BevSpec> output_;  // the env's geometry when it differs from the model's
  BevNetwork net_{nullptr};
  std::vector<std::array<double, 3>> counts_;  // per class: true positives, false positives, false negatives
  // Per class, per probability bin (kBins over [0, 1]): labelled-positive and -negative pixels.
  static constexpr int kBins = 100;
  std::vector<std::vector<std::array<double, 2>>> hist_;
  std::int64_t frames_ = 0;
};

std::unique_ptr<PerceptionTask> MakeBevTask(const nlohmann::json& config, const std::string& source);

}  // namespace sd
