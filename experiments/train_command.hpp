// `sumodrive train`: ROACH's PPO on a config's town and routes (rl/ppo_trainer.hpp), with
// env workers that are this same program (`sumodrive ppo-worker`, one SUMO per process),
// in-process evaluation between updates (leaderboard scoring on held-out routes, for
// best.pt) and a learning-curve plot. Training routes never include the town's test routes.
#pragma once

#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/traffic_sim.hpp"
#include "experiments/experiment_config.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

struct TrainOptions {
  std::string config_file, out_dir;
  bool resume = false;
  long updates = -1;        // stop after this many updates in total (tests); -1: ppo.total_steps
  double time_budget = -1;  // s of training in this invocation (-1: ppo.time_budget)
  bool quiet = false;
};
int RunTrain(const TrainOptions& options);

// `sumodrive export-policy`: a checkpoint without its optimiser state.
int RunExportPolicy(const std::string& in, const std::string& out);

struct WorkerOptions {
  std::string config_file;
  int control_fd = -1, shm_fd = -1, slot = 0;
  int routes = 0;  // the learner's route count: the worker's own routes, cycled to this many (0: as planned)
};
int RunPpoWorker(const WorkerOptions& options);
// The config a training worker in `slot` runs: with `ppo.towns`, its net is towns[slot mod N].
ExperimentConfig WorkerTownConfig(ExperimentConfig config, int slot);
// `routes` repeated in order up to `count` (the learner draws an index below its own count;
// another town's worker may have planned more or fewer). Empty when `routes` is.
std::vector<Route> CycleRoutes(const std::vector<Route>& routes, int count);

// Add `train`, `export-policy` and the internal `ppo-worker` (hidden from --help) to `app`.
// When the command line names one, it runs after parsing and stores its exit status in
// *exit_status.
void AddTrainCommand(CLI::App& app, int* exit_status);
void AddExportPolicyCommand(CLI::App& app, int* exit_status);
void AddPpoWorkerCommand(CLI::App& app, int* exit_status);

// The env a training worker runs: the config's env with ROACH's training terminations.
EnvConfig TrainingEnvConfig(const ExperimentConfig& config);
// The config's routes without any route that equals one of the town's test routes.
std::vector<Route> TrainingRoutes(const ExperimentConfig& config, TrafficSim& sim);

}  // namespace sd
