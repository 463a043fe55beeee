// RolloutBuffer: one PPO rollout, n_steps x n_envs transitions stored time-major on the
// learner's device, plus GAE (Schulman et al. 2016) and ROACH's exploration suggestions: for
// the last `horizon` steps before a termination, a Beta per action dimension that the
// exploration loss pulls the policy towards (SPEC.md "Reward and termination").
#pragma once

#include <torch/torch.h>

#include <vector>

#include "core/episode_monitor.hpp"

namespace sd {

struct RolloutBuffer {
  RolloutBuffer(int n_steps, int n_envs, int channels, int height, int width, int measurements,
                torch::Device device = torch::kCPU);

  int n_steps, n_envs;
  torch::Tensor bev;                  // (T, N, C, H, W) uint8
  torch::Tensor measurements;         // (T, N, M)
  torch::Tensor actions;              // (T, N, 2) in [0, 1] (the Beta's support)
  torch::Tensor log_probs;            // (T, N)
  torch::Tensor values;               // (T, N)
  torch::Tensor old_alpha, old_beta;  // (T, N, 2), the rollout policy
  torch::Tensor rewards;              // (T, N), incl. the bootstrap of time-limit truncations
  torch::Tensor dones;                // (T, N) 1 where the episode ended after this step
  torch::Tensor valid;                // (T, N) 0 for transitions of a dropped episode (dead worker)
  torch::Tensor explore_alpha, explore_beta, explore_mask;  // (T, N, 2)
  torch::Tensor expert_actions;  // (T, N, 2) the autopilot's action in [0, 1] (imitation loss)
  torch::Tensor expert_mask;     // (T, N) 1 where expert_actions holds a label
  // (T, N) 1 where the transition enters PPO's losses, KL and advantage normalisation; 0 for
  // the steps of an expert-driven env (PpoConfig::expert_envs), which feed imitation only.
  torch::Tensor policy_mask;
  torch::Tensor advantages, returns;  // (T, N), after ComputeGae

  // GAE with `last_values` (N) = V(observation after the last step).
  void ComputeGae(const torch::Tensor& last_values, double gamma, double lambda);
  // Marks exploration suggestions on the `horizon` steps of env `env` up to step `t`
  // (inclusive, same episode only: stops at `episode_start`) for an episode ended by `end`.
  void MarkExploration(int env, int t, int episode_start, EpisodeEnd end, int horizon);
};

// A (T, N, ...) rollout tensor as (T N, ...), time-major (a view where the layout allows).
torch::Tensor FlattenSteps(const torch::Tensor& x);

// ROACH's suggested Beta (alpha, beta) per dimension (acc, steer) for an ending; mask 0 = none.
struct ExplorationSuggestion {
  double alpha[2] = {1, 1}, beta[2] = {1, 1};
  bool use[2] = {false, false};
};
ExplorationSuggestion SuggestionFor(EpisodeEnd end);

}  // namespace sd
