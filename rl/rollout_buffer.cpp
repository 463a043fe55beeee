#include "rl/rollout_buffer.hpp"

#include <algorithm>

namespace sd {

RolloutBuffer::RolloutBuffer(int t, int n, int c, int h, int w, int m, torch::Device device) : n_steps(t), n_envs(n) {
  const auto f = torch::TensorOptions().dtype(torch::kFloat32).device(device);
  bev = torch::zeros({t, n, c, h, w}, torch::TensorOptions().dtype(torch::kUInt8).device(device));
  measurements = torch::zeros({t, n, m}, f);
  actions = torch::zeros({t, n, 2}, f);
  log_probs = torch::zeros({t, n}, f);
  values = torch::zeros({t, n}, f);
  old_alpha = torch::ones({t, n, 2}, f);
  old_beta = torch::ones({t, n, 2}, f);
  rewards = torch::zeros({t, n}, f);
  dones = torch::zeros({t, n}, f);
  valid = torch::ones({t, n}, f);
  explore_alpha = torch::ones({t, n, 2}, f);
  explore_beta = torch::ones({t, n, 2}, f);
  explore_mask = torch::zeros({t, n, 2}, f);
  expert_actions = torch::full({t, n, 2}, 0.5, f);
  expert_mask = torch::zeros({t, n}, f);
  policy_mask = torch::ones({t, n}, f);
  advantages = torch::zeros({t, n}, f);
  returns = torch::zeros({t, n}, f);
}

void RolloutBuffer::ComputeGae(const torch::Tensor& last_values, double gamma, double lambda) {
  // Sequential over time on the CPU (T x N scalars), then copied back.
  const torch::Tensor r = rewards.cpu(), v = values.cpu(), d = dones.cpu(), lv = last_values.cpu().to(torch::kFloat32);
  torch::Tensor adv = torch::zeros_like(r);
  auto R = r.accessor<float, 2>();
  auto V = v.accessor<float, 2>();
  auto D = d.accessor<float, 2>();
  auto L = lv.accessor<float, 1>();
  auto A = adv.accessor<float, 2>();
  for (int e = 0; e < n_envs; ++e) {
    double gae = 0;
    for (int t = n_steps - 1; t >= 0; --t) {
      const double next_value = t == n_steps - 1 ? L[e] : V[t + 1][e];
      const double not_done = 1.0 - D[t][e];
      const double delta = R[t][e] + gamma * next_value * not_done - V[t][e];
      gae = delta + gamma * lambda * not_done * gae;
      A[t][e] = static_cast<float>(gae);
    }
  }
  advantages = adv.to(values.device());
  returns = advantages + values;
}

ExplorationSuggestion SuggestionFor(EpisodeEnd end) {
  ExplorationSuggestion s;
  switch (end) {
    case EpisodeEnd::Blocked:
      s.use[0] = true, s.alpha[0] = 2.5, s.beta[0] = 1.0;
      break;
    case EpisodeEnd::Deviation:
      s.use[0] = true, s.alpha[0] = 2.5, s.beta[0] = 1.0;
      s.use[1] = true, s.alpha[1] = 1.0, s.beta[1] = 1.0;
      break;
    case EpisodeEnd::Collision:
    case EpisodeEnd::RedLight:
    case EpisodeEnd::StopSign:
      s.use[0] = true, s.alpha[0] = 1.0, s.beta[0] = 1.5;
      break;
    default:
      break;
  }
  return s;
}

void RolloutBuffer::MarkExploration(int env, int t, int episode_start, EpisodeEnd end, int horizon) {
  const ExplorationSuggestion s = SuggestionFor(end);
  if (!s.use[0] && !s.use[1]) return;
  const int from = std::max({0, episode_start, t - horizon + 1});
  for (int d = 0; d < 2; ++d) {
    if (!s.use[d]) continue;
    auto range = [&](torch::Tensor& x) { return x.slice(0, from, t + 1).select(1, env).select(1, d); };
    range(explore_alpha).fill_(s.alpha[d]);
    range(explore_beta).fill_(s.beta[d]);
    range(explore_mask).fill_(1.0);
  }
}

torch::Tensor FlattenSteps(const torch::Tensor& x) {
  std::vector<int64_t> shape = {x.size(0) * x.size(1)};
  for (int64_t d = 2; d < x.dim(); ++d) shape.push_back(x.size(d));
  return x.reshape(shape);
}

}  // namespace sd
