// The `learner` stage of `sumodrive bench`: PPO minibatch updates (gather, forward, PPO loss,
// backward, gradient-norm clipping, Adam; rl/ppo_update.cpp's PpoUpdate itself) of ROACH's
// network at the config's observation shape, ppo.batch_size and ppo.threads, on a synthetic
// rollout of 2 x batch_size samples drawn from a seeded generator (values in the ranges of a
// real rollout; every sample labelled for the imitation term, weight 1). The reference is
// scripts/bench/roach_net_pytorch.py (the same network and update in PyTorch).
#pragma once

#include "rl/policy_network.hpp"
#include "rl/ppo_config.hpp"

namespace sd {

struct LearnerBenchResult {
  double samples_per_second = 0;  // minibatch samples / s of wall time (after one warm-up minibatch)
  int minibatches = 0;            // timed minibatch updates
  int batch = 0, threads = 0;     // ppo.batch_size, ppo.threads
  double seconds = 0;             // wall time of the timed minibatches, s
};

// Times `minibatches` (>= 1) minibatch updates after one untimed one; sets LibTorch's
// intra-op threads to ppo.threads.
LearnerBenchResult TimeLearner(const PolicyShape& shape, const PpoConfig& ppo, int minibatches);

// The collection side: env steps per second of the learner's batched action draws (forward
// pass without autograd, Beta sample, log-probability) at batch ppo.n_envs, over `calls`
// calls after one untimed one, with ppo.threads.
double TimeLearnerAct(const PolicyShape& shape, const PpoConfig& ppo, int calls);

}  // namespace sd
