// PpoConfig: every hyperparameter of ROACH's PPO (SPEC.md "PPO") and of the training run
// around it (env count, rollout length, checkpoints, evaluation, traffic per episode). The
// defaults are the paper's; experiments/configs/ppo_cpu.yaml sizes them for a 2-core CPU.
#pragma once

#include <array>
#include <cstdint>

namespace sd {

struct PpoConfig {
  // Optimisation (ROACH).
  double learning_rate = 1e-5;
  double adam_eps = 1e-5;
  int n_steps = 2048;    // rollout steps per env per update
  int batch_size = 256;  // minibatch
  int epochs = 20;
  double gamma = 0.99;
  double gae_lambda = 0.9;
  double clip_range = 0.2;
  double value_coef = 0.5;
  double entropy_coef = 0.01;
  double exploration_coef = 0.05;
  double max_grad_norm = 0.5;
  double target_kl = 0.015;       // stop an update's epochs when the mean KL exceeds this
  int kl_stops_per_halving = 8;   // halve the learning rate after every this many KL stops; 0 = constant
                                  // learning rate (the config's, also on resume)
  int exploration_horizon = 100;  // steps before a termination that get exploration suggestions
  bool normalize_advantage = true;
  double init_concentration = 1.0;  // initial Beta alpha = beta
  // Imitation of the autopilot on the states the policy visits (DAgger-style auxiliary
  // loss: -log pi(a_autopilot | s)), weight `imitation_coef` decaying linearly to 0 over
  // `imitation_decay_steps` env steps (0 = constant). Not in ROACH; 0 = off (the paper).
  double imitation_coef = 0.0;
  std::int64_t imitation_decay_steps = 0;
  // Expert-driven envs (DAgger's beta): envs 0 .. expert_envs-1 execute the autopilot's label
  // instead of the policy's sample (each step the policy's sample instead with probability
  // `expert_env_policy_prob`), so the labels cover states the policy rarely reaches (waiting
  // at a red light or a stop sign). Their transitions enter the imitation term only (the
  // rollout's policy_mask): not PPO's policy, value, entropy or exploration losses, the KL or
  // the advantage normalisation. Needs imitation_coef > 0; 0 = off.
  int expert_envs = 0;
  double expert_env_policy_prob = 0.0;
  // Behaviour cloning first (not in ROACH): during the first `pretrain_updates` updates every
  // env executes the autopilot's label (expert_env_policy_prob applies) and no PPO update runs;
  // their labelled transitions are kept in memory, and after the last of them `pretrain_steps`
  // minibatches of behaviour cloning (rl/behaviour_cloning.hpp) fit the policy to them. Then
  // PPO (with the imitation term if imitation_coef > 0) starts from the cloned policy, its
  // episodes restarted. The phase is saved only as a whole: a run stopped inside it saves
  // nothing, and --resume starts it again (the same draws, the same result). 0 = off.
  int pretrain_updates = 0;
  int pretrain_steps = 0;  // behaviour-cloning minibatches of batch_size

  // The run.
  int n_envs = 6;
  std::int64_t total_steps = 10'000'000;  // env steps
  int checkpoint_every = 10;              // updates; episodes restart on these boundaries
  int eval_every = 20;                    // updates (0 = never)
  int threads = 2;                        // LibTorch intra-op threads (the PPO update)
  // Intra-op threads of the collection's small-batch forward passes (0: `threads`). With the
  // workers stepping on the same cores, one thread avoids waiting on a descheduled sibling.
  int collect_threads = 0;
  // Collect with the envs in two halves: each half's batched forward runs while the other
  // half's workers step (double-buffered, as EnvPool's async mode). Deterministic, but the
  // action draws come in another order than with false, so the results differ. Off by default:
  // measured slower on 2 cores (README "PPO throughput": the half-batch forward's two threads
  // compete with the stepping workers, 53 % more learner CPU per update).
  bool async_halves = false;
  std::uint64_t seed = 0;
  std::array<int, 2> vehicles = {100, 160};     // background vehicles per episode, uniform [min, max]
  std::array<int, 2> pedestrians = {120, 300};  // pedestrians per episode
  // m into the route where a training episode starts, uniform [min, max] (clamped to the route;
  // {0, 0}: the env's start). Starting part-way sees more junctions per step.
  std::array<int, 2> start_offset = {0, 0};
  double worker_timeout = 120.0;  // s without a reply before a worker is killed and replaced
  double time_budget = 0;         // s of training wall time per invocation (0 = none)
};

// The imitation weight after `env_steps` steps of training.
inline double ImitationCoef(const PpoConfig& c, std::int64_t env_steps) {
  if (c.imitation_coef <= 0) return 0.0;
  if (c.imitation_decay_steps <= 0) return c.imitation_coef;
  const double left = 1.0 - static_cast<double>(env_steps) / static_cast<double>(c.imitation_decay_steps);
  return left > 0 ? c.imitation_coef * left : 0.0;
}

}  // namespace sd
