// PerceptionTrainer: the one training loop of every predictor (PerceptionTask): Adam(W) with a
// 1-cycle (or constant) learning-rate schedule over a planned number of steps, gradient-norm
// clipping, periodic validation (best.pt by the task's score), checkpoints (last.pt) every few
// minutes and at the end, an optional wall-clock budget, and resume from last.pt bit for bit
// (optimiser, step, position in the epoch and RNG states are in the checkpoint). Logs:
// OUT/train_log.csv (one row per step) and OUT/eval_log.csv (one row per validation); progress
// with rate and ETA on stderr.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "perception/perception_task.hpp"

namespace sd {

struct PerceptionTrainConfig {
  int epochs = 10;
  int batch_size = 16;
  double lr = 1e-3;                   // peak (1-cycle) or constant learning rate
  std::string schedule = "onecycle";  // onecycle | constant
  double pct_start = 0.3;             // 1-cycle: share of the steps spent warming up
  double div_factor = 25.0;           // 1-cycle: start lr = lr / div_factor
  double final_div_factor = 1e3;      // 1-cycle: final lr = start lr / final_div_factor
  double weight_decay = 0.0;          // AdamW's decoupled decay (0: Adam)
  double grad_clip = 5.0;             // max global gradient norm, 0 = off
  std::int64_t max_steps = 0;         // planned steps; 0 = epochs x batches per epoch
  double time_budget_s = 0;           // total training wall time over all resumes; 0 = none
  int threads = 2;                    // LibTorch intra-op threads
  std::uint64_t seed = 0;
  int frame_stride = 1;        // train on every k-th frame of the train split
  int eval_every_steps = 500;  // 0 = only at the end
  int eval_frames = 1000;      // validation frames per evaluation (evenly spread), 0 = all
  double checkpoint_every_s = 300;
  std::string device = "cpu";  // cpu | cuda
  bool log_every_step = true;
  // Warm start: copy every parameter and buffer of this checkpoint whose name and shape match
  // (e.g. a four-class BEV model from the static one: all but the head). "" = from scratch.
  std::string init_from;
};

struct PerceptionTrainOptions {
  std::string data_dir, out_dir;
  bool resume = false;
  bool quiet = false;
  std::string config_text;  // stored in the checkpoint (what the model was trained with)
  std::string config_file;
};

struct PerceptionTrainResult {
  std::int64_t steps = 0, planned_steps = 0;
  bool finished = false;  // false: stopped by the time budget (resume to go on)
  double elapsed_s = 0;
  nlohmann::json last_metrics, best_metrics;
};

PerceptionTrainResult TrainPerception(PerceptionTask& task, const PerceptionTrainConfig& config,
                                      const PerceptionTrainOptions& options);

// Learning rate at `step` of `total` under `config`'s schedule.
double ScheduledLearningRate(const PerceptionTrainConfig& config, std::int64_t step, std::int64_t total);

// Evaluates `task` on every `stride`-th frame of `reader` (or `max_frames` evenly spread).
nlohmann::json EvaluatePerception(PerceptionTask& task, const DatasetReader& reader, torch::Device device,
                                  int batch_size, std::int64_t max_frames = 0, bool quiet = true);

torch::Device ParseTorchDevice(const std::string& name, const std::string& source);

}  // namespace sd
