// StopTask: the stop-zone predictor (SPEC.md "Predictors (paper)"): an EfficientNet on the front
// camera says whether the ego is affected by a red light (Batch::red_light), trained with
// BCE and a positive weight; at run time p >= threshold (0.4) sets the stop-zone channel.
// Metrics: precision, recall, F1 at the threshold and the exact ROC AUC over all frames.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "perception/efficientnet_b0.hpp"
#include "perception/perception_task.hpp"

namespace sd {

// The model config (YAML `model:` section of type stop). Every key is optional.
struct StopConfig {
  std::string camera = "front";  // camera of the rig the classifier looks through
  // px of the native image cut off at each side before resizing (0: the whole image). A crop
  // keeps the far-side heads at full resolution for a cheaper network (e.g. the middle
  // 160 x 64 of the 320 x 160 front image: top 24, bottom 72, left 80, right 80).
  int crop_top = 0;
  int crop_bottom = 0;  // bonnet, near road
  int crop_left = 0;
  int crop_right = 0;
  int input_width = 224;          // px, the (cropped) image is resized to this before the network
  int input_height = 112;         // px
  double width_multiplier = 1.0;  // EfficientNet scaling (1.0 / 1.0 = B0)
  double depth_multiplier = 1.0;
  double dropout = 0.2;           // before the classifier's linear layer
  double stochastic_depth = 0.0;  // EfficientNet's drop-path probability (0 = off)
  double pos_weight = 3.0;        // BCE weight of the positive (red light) frames
  double threshold = 0.4;         // p >= threshold: affected by a red light (run time and metrics)
  bool augment = true;            // training: brightness/contrast/colour jitter, small translation

  // Reads and validates the keys; unknown keys and bad values are ConfigError naming `source`.
  static StopConfig FromJson(const nlohmann::json& config, const std::string& source);
  nlohmann::json ToJson() const;  // every key, resolved
};

// Image preprocessing shared by training and inference: (B, H, W, 3) uint8 RGB rows top to
// bottom, any device -> (B, 3, height, width) float on the same device, resized (bilinear,
// antialiased when shrinking) and mapped to [-0.5, 0.5] (value / 255 - 0.5).
torch::Tensor PreprocessImages(const torch::Tensor& rgb, int width, int height);

// Binary-classifier metrics of scores in [0, 1] against 0/1 labels.
struct BinaryMetrics {
  double precision = 0, recall = 0, f1 = 0;  // at `threshold` (score >= threshold is positive); 0 when undefined
  double auc = 0;                            // ROC AUC, ties counted half; NaN without both classes
  std::int64_t frames = 0, positives = 0;
};
BinaryMetrics ComputeBinaryMetrics(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels,
                                   double threshold);
// Exact ROC AUC (Mann-Whitney U with mid-ranks for ties); NaN when one class is absent.
double RocAuc(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels);

class StopTask : public PerceptionTask {
 public:
  explicit StopTask(const StopConfig& config);

  std::string model_type() const override { return "stop"; }
  std::shared_ptr<torch::nn::Module> module() override { return net_.ptr(); }
  TaskNeeds needs() const override { return {/*bev=*/false, /*cameras=*/true}; }

  // Also records the configured camera's index in the dataset's rig, the rig's camera count and
  // the camera's native size, which Loss and AccumulateMetrics use to pick the image out of
  // Batch::rgb. Refuses a dataset without cameras, without the camera, or whose camera differs
  // from the one already recorded (another dataset or the checkpoint).
  void CheckDataset(const DatasetReader& reader) const override;

  torch::Tensor Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) override;

  void ResetMetrics() override;
  void AccumulateMetrics(const Batch& batch, torch::Device device) override;
  // {"model":"stop","precision","recall","f1","auc" (null without both classes),"threshold","frames","positives"}
  nlohmann::json Metrics() const override;
  std::string MetricsTable() const override;
  double Score(const nlohmann::json& metrics) const override;  // F1

  // {"config": StopConfig::ToJson(), "camera": {"name", "width", "height"}} (native size; 0 until known).
  nlohmann::json ModelMeta() const override;
  // Refuses a checkpoint whose camera name, input size or multipliers differ (naming the key),
  // or whose camera's native size differs from the one recorded by CheckDataset. When no size is
  // recorded yet (a model loaded for inference), the checkpoint's camera size is adopted.
  void CheckCompatible(const nlohmann::json& checkpoint_meta, const std::string& checkpoint_path) const override;

  // Run time: probability that the ego is affected by a red light, from one image of the
  // configured camera (height x width x 3 RGB8 rows top to bottom, the camera's native size;
  // ConfigError when it differs from the size trained on). Eval mode and no gradients for the
  // call (the module's mode is restored); the module must already be on `device`.
  float Probability(const std::uint8_t* rgb, int width, int height, torch::Device device);
  bool Affected(float p) const { return p >= config_.threshold; }

  // The network's input from (B, H, W, 3) uint8 RGB images of the camera (native size): the
  // crop_* rows and columns cut off, then PreprocessImages to input_width x input_height.
  // ConfigError when the crop leaves fewer than 32 rows or columns.
  torch::Tensor Preprocess(const torch::Tensor& rgb) const;

  // The network's logits for a batch: the configured camera's images, preprocessed (augmented
  // when `rng` is given) -> (B).
  torch::Tensor Logits(const Batch& batch, torch::Device device, std::mt19937_64* rng);

  const StopConfig& config() const { return config_; }
  EfficientNet& net() { return net_; }

 private:
  // The camera's place in the rig and native size (set by CheckDataset / CheckCompatible).
  struct CameraBinding {
    int index = -1, count = 0;  // index in the rig order; cameras per frame
    int width = 0, height = 0;  // px, native
  };
  // Training augmentation of preprocessed images (B, 3, h, w), draws from `rng`.
  torch::Tensor Augment(const torch::Tensor& x, std::mt19937_64& rng) const;
  void RequireBound(const char* caller) const;

  StopConfig config_;
  EfficientNet net_{nullptr};
  mutable CameraBinding camera_;
  std::vector<float> scores_;
  std::vector<std::uint8_t> labels_;
};

std::unique_ptr<PerceptionTask> MakeStopTask(const nlohmann::json& config, const std::string& source);

}  // namespace sd
