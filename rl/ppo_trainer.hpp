// PpoTrainer: ROACH's PPO training run. Rollouts from a VecEnv of worker processes (one
// batched forward pass per tick for all workers), GAE, PPO updates, the KL-stop learning-rate
// schedule, a CSV row per update, periodic evaluation (a callback: leaderboard DS on
// held-out routes), and checkpoints in `out_dir`: last.pt (with the optimiser, for resuming)
// every `checkpoint_every` updates and at the end, best.pt (the policy alone) at the best
// evaluation DS. Episodes restart on checkpoint
// boundaries and at every (re)start, so "train 2 updates, stop, resume for 1" gives the same
// parameters as "train 3 updates" (checkpoint_every 1 or 2). Besides train_log.csv (one row
// per update) and eval_log.csv, episodes.csv has one row per finished episode (its route,
// traffic, length, return and what ended it). Every random draw (episode
// routes, seeds, traffic; action samples; minibatch order) comes from generators seeded by
// `ppo.seed` and saved in the checkpoint.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rl/gradient_sync.hpp"
#include "rl/policy_network.hpp"
#include "rl/ppo_config.hpp"
#include "rl/vec_env.hpp"

namespace sd {

struct EvalSummary {
  double driving_score = 0, route_completion = 0, infraction_score = 0;
  int episodes = 0;
};

struct TrainerSetup {
  PpoConfig ppo;
  PolicyShape shape;
  torch::Device device = torch::kCPU;
  std::string out_dir;
  bool resume = false;
  long max_updates = -1;                              // stop after this many updates in total (-1: total_steps decides)
  std::vector<std::string> worker_argv;               // program + args of an env worker (VecEnv appends its fds)
  std::shared_ptr<PredictorServer> predictors;        // optional: the workers' predictors, batched here
  int num_routes = 0;                                 // training routes the workers know (episode route index < this)
  nlohmann::json meta;                                // stored in every checkpoint (observation, config)
  std::function<EvalSummary(RoachPolicy&)> evaluate;  // optional
  std::function<void(const std::string& out_dir)> after_update;  // optional (plots)
  bool quiet = false;
  // DD-PPO (rl/gradient_sync.hpp; null: one process): every rank trains with its own workers
  // and the same parameters. Steps count over all ranks (total_steps, env_steps); rank r > 0
  // draws its episodes, actions and minibatches from RankSeed streams (on resume: derived from
  // the checkpoint's); the loop stops when any rank is asked to.
  GradientSync* sync = nullptr;
};

// Runs (or resumes) training; returns 0 when it reached its step or update target or spent its
// time budget, 128 + the signal (130, 143) when it stopped on SIGINT / SIGTERM (after finishing
// the update in progress and saving last.pt; resume to continue).
int TrainPpo(const TrainerSetup& setup);

}  // namespace sd
