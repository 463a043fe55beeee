// `sumodrive train-perception` and `sumodrive eval-perception`: train one predictor (bev,
// route, stop) on a driving dataset with perception/perception_trainer, and measure a
// checkpoint (or the localiser) on a split. A config has a `model:` section (the model's keys,
// perception/<model>) and a `train:` section (PerceptionTrainConfig); the defaults per model are
// experiments/configs/perception_<model>.yaml. Returns the exit status.
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

struct TrainPerceptionOptions {
  std::string model;        // bev | route | stop
  std::string config_file;  // "" = experiments/configs/perception_<model>.yaml
  std::string data_dir, out_dir;
  bool resume = false;
  bool quiet = false;
  double time_budget_s = -1;  // overrides train.time_budget_s when >= 0
};

struct EvalPerceptionOptions {
  std::string model;        // bev | route | stop | localization
  std::string ckpt;         // not needed for localization
  std::string config_file;  // localization: its `localization:` section (noise, window)
  std::string data_dir;
  std::string split = "val";  // val | train | all
  bool json = false;
  int max_frames = 0;  // 0 = every frame of the split
  int batch_size = 16;
  int threads = 2;
};

int RunTrainPerception(const TrainPerceptionOptions& options);
int RunEvalPerception(const EvalPerceptionOptions& options);
std::string DefaultPerceptionConfig(const std::string& model);

// Add `train-perception`, `eval-perception` and `export-perception` (a checkpoint without its
// optimiser state, perception/perception_checkpoint.hpp) to `app`. When the command line names
// one, it runs after parsing and stores its exit status in *exit_status.
void AddTrainPerceptionCommand(CLI::App& app, int* exit_status);
void AddEvalPerceptionCommand(CLI::App& app, int* exit_status);
void AddExportPerceptionCommand(CLI::App& app, int* exit_status);

}  // namespace sd
