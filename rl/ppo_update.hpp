// One PPO update (SPEC.md "PPO"): `epochs` passes of shuffled minibatches over a rollout,
// clipped surrogate + value loss + entropy bonus + ROACH's exploration loss, gradient-norm
// clipping, and an early stop of the remaining epochs when the mean KL(old || new) of an
// epoch exceeds target_kl. Minibatch order comes from `gen`, so an update is reproducible.
#pragma once

#include <torch/torch.h>

#include "rl/gradient_sync.hpp"
#include "rl/policy_network.hpp"
#include "rl/ppo_config.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {

struct PpoLossTerms {
  torch::Tensor total, policy, value, entropy, exploration;  // scalars; entropy is the mean entropy
  torch::Tensor imitation;  // mean -log pi(autopilot action) over labelled samples (0 when none)
  torch::Tensor kl;         // mean KL(old || new), no grad
  torch::Tensor clip_fraction;
};

struct PpoMinibatch {
  torch::Tensor bev, measurements, actions, log_probs, advantages, returns, old_alpha, old_beta;
  torch::Tensor explore_alpha, explore_beta, explore_mask;
  torch::Tensor expert_actions, expert_mask;
  torch::Tensor policy_mask;           // 1: enters PPO's terms; 0: imitation only (undefined: all 1)
  bool advantages_normalized = false;  // already normalised over every rank's minibatch (DD-PPO)
};

// The minibatch of `rollout` at flat indices `idx` (into T x N).
PpoMinibatch Gather(const RolloutBuffer& rollout, const torch::Tensor& idx);
// `imitation_coef` weighs the imitation term (see PpoConfig; ImitationCoef gives the schedule).
// The policy, value, entropy and exploration terms, the KL, the clip fraction and the
// advantage normalisation are means over the samples of `mb.policy_mask`; the imitation term
// over every labelled sample.
PpoLossTerms PpoLoss(RoachPolicy& policy, const PpoMinibatch& mb, const PpoConfig& config, double imitation_coef = 0.0);

struct PpoUpdateStats {
  double policy_loss = 0, value_loss = 0, entropy = 0, exploration_loss = 0, kl = 0, clip_fraction = 0;
  double imitation_loss = 0;
  double explained_variance = 0;
  int epochs = 0;        // epochs run
  bool kl_stop = false;  // stopped early on KL
  long samples = 0;      // minibatch samples processed (for samples/s)
};

// `sync` (DD-PPO, rl/gradient_sync.hpp): every rank runs the same number of minibatches of the
// size every rank can fill, its gradients, advantage normalisation, KL stop and statistics
// reduced over the ranks; null (or one rank): the single-process update, unchanged.
PpoUpdateStats PpoUpdate(RoachPolicy& policy, torch::optim::Adam& optimizer, RolloutBuffer& rollout,
                         const PpoConfig& config, at::Generator& gen, double imitation_coef = 0.0,
                         GradientSync* sync = nullptr);

}  // namespace sd
