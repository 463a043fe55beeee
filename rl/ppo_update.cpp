#include "rl/ppo_update.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sd {
namespace {

// The minibatch's PPO mask (1 = the sample enters PPO's terms): policy_mask, or all ones.
torch::Tensor PolicyMask(const PpoMinibatch& mb) {
  if (mb.policy_mask.defined() && mb.policy_mask.numel() > 0) return mb.policy_mask.to(mb.advantages.dtype());
  return torch::ones_like(mb.advantages);
}

// Mean of the per-sample `x` over the samples of `mask`; `count` = their number (at least 1).
torch::Tensor MaskedMean(const torch::Tensor& x, const torch::Tensor& mask, const torch::Tensor& count) {
  return (x * mask).sum() / count;
}

// The advantages normalised with the mean and unbiased std of the masked samples (left as
// they are with one masked sample or none, or when already normalised or not asked for).
torch::Tensor NormalizedAdvantages(const PpoMinibatch& mb, const PpoConfig& c, const torch::Tensor& mask) {
  if (!c.normalize_advantage || mb.advantages_normalized) return mb.advantages;
  const double n = mask.sum().item<double>();
  if (n <= 1) return mb.advantages;
  const torch::Tensor mean = (mb.advantages * mask).sum() / n;
  const torch::Tensor var = ((mb.advantages - mean) * mask).pow(2).sum() / (n - 1);
  return (mb.advantages - mean) / (var.sqrt() + 1e-8);
}

// DD-PPO (rl/gradient_sync.hpp): the minibatch's advantages normalised with the mean and
// unbiased std of every rank's minibatch together (its PPO-masked samples).
void NormalizeAdvantagesOverRanks(GradientSync& sync, PpoMinibatch* mb) {
  if (sync.ranks() <= 1) return;
  const torch::Tensor m = PolicyMask(*mb).to(torch::kFloat64);
  const torch::Tensor a = mb->advantages.to(torch::kFloat64) * m;
  std::array<double, 3> v = {m.sum().item<double>(), a.sum().item<double>(), (a * a).sum().item<double>()};
  sync.AllReduceSum(std::span<double>(v));
  const double mean = v[0] > 0 ? v[1] / v[0] : 0.0;
  const double var = v[0] > 1 ? std::max(0.0, (v[2] - v[0] * mean * mean) / (v[0] - 1)) : 0.0;
  mb->advantages = (mb->advantages - mean) / (std::sqrt(var) + 1e-8);
  mb->advantages_normalized = true;
}

// The epoch's KL sum and minibatch count over every rank.
void SumOverRanks(GradientSync& sync, double* kl_sum, int* kl_count) {
  if (sync.ranks() <= 1) return;
  std::array<double, 2> v = {*kl_sum, static_cast<double>(*kl_count)};
  sync.AllReduceSum(std::span<double>(v));
  *kl_sum = v[0];
  *kl_count = static_cast<int>(v[1]);
}

// The update's statistics as means over the ranks; the parameters checked equal on every rank.
void AverageStatsAndCheckParameters(GradientSync& sync, RoachPolicy& policy, PpoUpdateStats* st) {
  if (sync.ranks() <= 1) return;
  std::array<double*, 8> f = {&st->policy_loss, &st->value_loss,    &st->entropy,        &st->exploration_loss,
                              &st->kl,          &st->clip_fraction, &st->imitation_loss, &st->explained_variance};
  std::array<double, 9> v{};
  for (std::size_t i = 0; i < f.size(); ++i) v[i] = *f[i] / sync.ranks();
  v[8] = static_cast<double>(st->samples);
  sync.AllReduceSum(std::span<double>(v));
  for (std::size_t i = 0; i < f.size(); ++i) *f[i] = v[i];
  st->samples = static_cast<long>(v[8]);
  sync.CheckSame(ParameterHash(policy));
}

}  // namespace

PpoMinibatch Gather(const RolloutBuffer& r, const torch::Tensor& idx) {
  auto flat = [&](const torch::Tensor& x) { return FlattenSteps(x).index_select(0, idx); };
  PpoMinibatch mb;
  mb.bev = flat(r.bev);
  mb.measurements = flat(r.measurements);
  mb.actions = flat(r.actions);
  mb.log_probs = flat(r.log_probs);
  mb.advantages = flat(r.advantages);
  mb.returns = flat(r.returns);
  mb.old_alpha = flat(r.old_alpha);
  mb.old_beta = flat(r.old_beta);
  mb.explore_alpha = flat(r.explore_alpha);
  mb.explore_beta = flat(r.explore_beta);
  mb.explore_mask = flat(r.explore_mask);
  mb.expert_actions = flat(r.expert_actions);
  mb.expert_mask = flat(r.expert_mask);
  mb.policy_mask = flat(r.policy_mask);
  return mb;
}

PpoLossTerms PpoLoss(RoachPolicy& policy, const PpoMinibatch& mb, const PpoConfig& c, double imitation_coef) {
  const PolicyOutput out = policy->Forward(mb.bev, mb.measurements);
  const torch::Tensor log_prob = out.dist.LogProb(mb.actions).sum(1);
  const torch::Tensor m = PolicyMask(mb), n = m.sum().clamp_min(1.0);
  const torch::Tensor adv = NormalizedAdvantages(mb, c, m);
  const torch::Tensor ratio = torch::exp(log_prob - mb.log_probs);
  const torch::Tensor s1 = ratio * adv;
  const torch::Tensor s2 = torch::clamp(ratio, 1.0 - c.clip_range, 1.0 + c.clip_range) * adv;
  PpoLossTerms t;
  t.policy = -MaskedMean(torch::min(s1, s2), m, n);
  t.value = MaskedMean((out.value - mb.returns).pow(2), m, n);
  t.entropy = MaskedMean(out.dist.Entropy().sum(1), m, n);
  const BetaDistribution suggested{mb.explore_alpha, mb.explore_beta};
  t.exploration = MaskedMean((BetaKl(out.dist, suggested) * mb.explore_mask).sum(1), m, n);
  t.total = t.policy + c.value_coef * t.value - c.entropy_coef * t.entropy + c.exploration_coef * t.exploration;
  if (mb.expert_mask.defined() && mb.expert_mask.numel() > 0) {
    const torch::Tensor labelled = mb.expert_mask.sum().clamp_min(1.0);
    t.imitation = -(out.dist.LogProb(mb.expert_actions).sum(1) * mb.expert_mask).sum() / labelled;
    if (imitation_coef > 0) t.total = t.total + imitation_coef * t.imitation;
  } else {
    t.imitation = torch::zeros({}, t.total.options());
  }
  {
    torch::NoGradGuard no_grad;
    const BetaDistribution old{mb.old_alpha, mb.old_beta};
    const BetaDistribution now{out.dist.alpha.detach(), out.dist.beta.detach()};
    t.kl = MaskedMean(BetaKl(old, now).sum(1), m, n);
    t.clip_fraction = MaskedMean(((ratio.detach() - 1).abs() > c.clip_range).to(torch::kFloat32), m, n);
  }
  return t;
}

PpoUpdateStats PpoUpdate(RoachPolicy& policy, torch::optim::Adam& optimizer, RolloutBuffer& rollout, const PpoConfig& c,
                         at::Generator& gen, double imitation_coef, GradientSync* sync) {
  PpoUpdateStats st;
  const torch::Tensor valid_idx = rollout.valid.reshape({-1}).nonzero().squeeze(1).to(torch::kCPU, torch::kLong);
  const int64_t n_local = valid_idx.size(0);
  const int64_t n = sync ? static_cast<int64_t>(sync->MinOverRanks(static_cast<double>(n_local))) : n_local;
  if (n == 0) return st;
  const int64_t bs = std::max<int64_t>(1, std::min<int64_t>(c.batch_size, n));
  const torch::Device device = rollout.values.device();
  int batches = 0;
  for (int epoch = 0; epoch < c.epochs; ++epoch) {
    const torch::Tensor perm = valid_idx.index_select(0, torch::randperm(n_local, gen, torch::kLong));
    double kl_sum = 0;
    int kl_count = 0;
    for (int64_t start = 0; start + bs <= n; start += bs) {
      const torch::Tensor idx = perm.slice(0, start, std::min(start + bs, n)).to(device);
      PpoMinibatch mb = Gather(rollout, idx);
      if (sync && c.normalize_advantage) NormalizeAdvantagesOverRanks(*sync, &mb);
      PpoLossTerms t = PpoLoss(policy, mb, c, imitation_coef);
      optimizer.zero_grad();
      t.total.backward();
      if (sync) AverageGradients(*sync, policy);
      torch::nn::utils::clip_grad_norm_(policy->parameters(), c.max_grad_norm);
      optimizer.step();
      st.policy_loss += t.policy.item<double>();
      st.value_loss += t.value.item<double>();
      st.entropy += t.entropy.item<double>();
      st.exploration_loss += t.exploration.item<double>();
      st.imitation_loss += t.imitation.item<double>();
      st.clip_fraction += t.clip_fraction.item<double>();
      const double kl = t.kl.item<double>();
      st.kl += kl;
      kl_sum += kl;
      ++kl_count;
      ++batches;
      st.samples += idx.size(0);
    }
    st.epochs = epoch + 1;
    if (sync) SumOverRanks(*sync, &kl_sum, &kl_count);
    if (c.target_kl > 0 && kl_count > 0 && kl_sum / kl_count > c.target_kl) {
      st.kl_stop = true;
      break;
    }
  }
  if (batches > 0) {
    st.policy_loss /= batches;
    st.value_loss /= batches;
    st.entropy /= batches;
    st.exploration_loss /= batches;
    st.imitation_loss /= batches;
    st.kl /= batches;
    st.clip_fraction /= batches;
  }
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor mask = (rollout.valid * rollout.policy_mask).reshape({-1}) > 0;
    const torch::Tensor v = rollout.values.reshape({-1}).masked_select(mask);
    const torch::Tensor r = rollout.returns.reshape({-1}).masked_select(mask);
    const double var_r = r.var().item<double>();
    st.explained_variance = var_r > 0 ? 1.0 - (r - v).var().item<double>() / var_r : 0.0;
  }
  if (sync) AverageStatsAndCheckParameters(*sync, policy, &st);
  return st;
}

}  // namespace sd
