// PerceptionTask: what the generic trainer (perception_trainer) and evaluator need from one
// learned predictor (BEV segmentation, desired route, stop classifier): its network, what it
// reads from the dataset, its training loss, its offline metrics and the record of its shape
// that goes into the checkpoint. One implementation per model type; MakePerceptionTask in
// perception_task_factory.hpp builds them by name. Torch-heavy: include only from perception
// and command implementation files.
#pragma once

#include <torch/torch.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "perception/dataset/batch_loader.hpp"
#include "perception/dataset/dataset_reader.hpp"

namespace sd {

// Which parts of a frame the loader must fill for this task.
struct TaskNeeds {
  bool bev = true;       // Batch::bev (the privileged planes: labels or inputs)
  bool cameras = false;  // Batch::rgb (JPEG decoded)
};

// Named scalars of one training step or one evaluation (for logs).
using TaskStats = std::map<std::string, double>;

class PerceptionTask {
 public:
  virtual ~PerceptionTask() = default;

  // "bev" | "route" | "stop" (the checkpoint's model type and the command's --model).
  virtual std::string model_type() const = 0;
  // The network (parameters, train/eval mode, device moves, save/load).
  virtual std::shared_ptr<torch::nn::Module> module() = 0;
  virtual TaskNeeds needs() const = 0;

  // Throws ConfigError naming the dataset folder and what is missing or different (e.g. no
  // cameras, another camera rig, fewer BEV planes) when the dataset cannot feed this model.
  virtual void CheckDataset(const DatasetReader& reader) const = 0;

  // Training loss of one batch (module in train mode, gradients on). Augmentation draws from
  // `rng` only. Fills `stats` with per-term values for the CSV log.
  virtual torch::Tensor Loss(const Batch& batch, torch::Device device, std::mt19937_64& rng, TaskStats& stats) = 0;

  // Offline metrics (module in eval mode, no gradients): reset, accumulate batches, read.
  virtual void ResetMetrics() = 0;
  virtual void AccumulateMetrics(const Batch& batch, torch::Device device) = 0;
  // One JSON object in eval-perception's contract, e.g. {"model": "bev", "iou": {"road": ..}}
  // or {"model": "stop", "precision": .., "recall": .., "f1": .., "auc": ..}.
  virtual nlohmann::json Metrics() const = 0;
  // A plain-text table of Metrics() for the terminal.
  virtual std::string MetricsTable() const = 0;
  // After AccumulateMetrics over calibration frames (training data, never validation), adopts
  // the run-time parameters they suggest, e.g. per-class thresholds; false when the task has
  // none. The trainer calls it before each validation.
  virtual bool AdoptCalibration() { return false; }
  // Whether AdoptCalibration does anything (the trainer skips the calibration pass otherwise).
  virtual bool calibrates() const { return false; }
  // Higher is better: what selects best.pt (e.g. mean IoU, F1).
  virtual double Score(const nlohmann::json& metrics) const = 0;

  // The model's own record for the checkpoint: its config (architecture, input size, classes,
  // thresholds) and, for camera models, the camera rig. CheckCompatible throws ConfigError
  // naming the first difference between a checkpoint's record and this task's.
  virtual nlohmann::json ModelMeta() const = 0;
  virtual void CheckCompatible(const nlohmann::json& checkpoint_meta, const std::string& checkpoint_path) const = 0;
};

}  // namespace sd
