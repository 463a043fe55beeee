#include "experiments/bench_learner.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>

#include "rl/ppo_update.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {
namespace {

// Fills `r` with values in the ranges of a real rollout, from `gen`.
void FillSynthetic(RolloutBuffer& r, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  auto uniform = [&](torch::Tensor& x, double lo, double hi) { x.uniform_(lo, hi, gen); };
  r.bev.random_(0, 256, gen);
  uniform(r.measurements, 0, 1);
  uniform(r.actions, 0.01, 0.99);
  uniform(r.log_probs, -1, 0);
  uniform(r.values, -1, 1);
  uniform(r.advantages, -1, 1);
  uniform(r.returns, -1, 1);
  uniform(r.old_alpha, 1.5, 2.5);
  uniform(r.old_beta, 1.5, 2.5);
  r.explore_alpha.fill_(2.5);
  r.explore_mask.copy_(torch::rand(r.explore_mask.sizes(), gen) < 0.1);
  uniform(r.expert_actions, 0.02, 0.98);
  r.expert_mask.fill_(1);
}

}  // namespace

LearnerBenchResult TimeLearner(const PolicyShape& shape, const PpoConfig& ppo, int minibatches) {
  at::set_num_threads(std::max(1, ppo.threads));
  torch::manual_seed(0);
  RoachPolicy policy(shape);
  torch::optim::Adam optimizer(policy->parameters(), torch::optim::AdamOptions(ppo.learning_rate).eps(ppo.adam_eps));
  const int bs = std::max(1, ppo.batch_size);
  RolloutBuffer rollout(2 * bs, 1, shape.channels, shape.height, shape.width, shape.measurements);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(1);
  FillSynthetic(rollout, gen);
  PpoConfig c = ppo;
  c.batch_size = bs;
  c.target_kl = 0;  // every epoch runs
  c.epochs = 1;
  PpoUpdate(policy, optimizer, rollout, c, gen, 1.0);  // warm-up: 2 minibatches
  c.epochs = (std::max(1, minibatches) + 1) / 2;
  const auto t0 = std::chrono::steady_clock::now();
  const PpoUpdateStats st = PpoUpdate(policy, optimizer, rollout, c, gen, 1.0);
  LearnerBenchResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.minibatches = static_cast<int>(st.samples / bs);
  r.batch = bs;
  r.threads = ppo.threads;
  r.samples_per_second = static_cast<double>(st.samples) / std::max(r.seconds, 1e-9);
  return r;
}

double TimeLearnerAct(const PolicyShape& shape, const PpoConfig& ppo, int calls) {
  at::set_num_threads(std::max(1, ppo.threads));
  torch::manual_seed(0);
  RoachPolicy policy(shape);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(2);
  const long n = std::max(1, ppo.n_envs);
  const torch::Tensor bev = torch::randint(0, 256, {n, shape.channels, shape.height, shape.width}, gen, torch::kUInt8);
  const torch::Tensor meas = torch::rand({n, shape.measurements}, gen);
  torch::Tensor acc = torch::zeros({n});
  auto act = [&] {
    torch::NoGradGuard no_grad;
    const PolicyOutput out = policy->Forward(bev, meas);
    const torch::Tensor x = out.dist.Sample(gen);
    acc += out.dist.LogProb(x).sum(1) + out.value;
  };
  act();
  const int k = std::max(1, calls);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < k; ++i) act();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(n) * k / std::max(s, 1e-9);
}

}  // namespace sd
