// ImitationBuffer keeps exactly the valid, labelled transitions of a rollout; CloneBehaviour fits
// the policy to a cue in the BEV that decides the label.
#include "rl/behaviour_cloning.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace sd {
namespace {

constexpr int kC = 15, kH = 32, kW = 32, kM = 6;

// A T x N rollout whose step t of env n has BEV value t * N + n everywhere (as a tag) and label
// (0.1 * n, 0.5); env 1 is unlabelled at odd steps, and env 0's step 2 is invalid.
RolloutBuffer TaggedRollout(int T, int N) {
  RolloutBuffer b(T, N, kC, kH, kW, kM);
  for (int t = 0; t < T; ++t)
    for (int n = 0; n < N; ++n) {
      b.bev[t][n].fill_(t * N + n);
      b.expert_actions[t][n][0] = 0.1f * n;
      b.expert_actions[t][n][1] = 0.5f;
    }
  b.valid.fill_(1);
  b.expert_mask.fill_(1);
  for (int t = 1; t < T; t += 2) b.expert_mask[t][1] = 0;
  b.valid[2][0] = 0;
  return b;
}

// A seeded small policy (32 x 32 BEV), its Adam (lr 1e-3) and a minibatch generator.
struct Learner {
  Learner() : policy(Shape()), opt(policy->parameters(), torch::optim::AdamOptions(1e-3)) {}
  static PolicyShape Shape() {
    torch::manual_seed(0);
    PolicyShape s;
    s.height = kH;
    s.width = kW;
    return s;
  }
  RoachPolicy policy;
  torch::optim::Adam opt;
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(7);
};

TEST(ImitationBuffer, KeepsTheValidLabelledTransitionsInTimeOrder) {
  ImitationBuffer buf(20, kC, kH, kW, kM);
  EXPECT_EQ(buf.Append(TaggedRollout(4, 2)), 5);  // 8 - 2 unlabelled - 1 invalid
  EXPECT_EQ(buf.size(), 5);
  const torch::Tensor idx = torch::arange(5, torch::kLong);
  const torch::Tensor tags = buf.bev(idx).select(1, 0).select(1, 0).select(1, 0).to(torch::kInt);
  const std::vector<int> want = {0, 1, 2, 5, 6};  // (t, n) = (0,0) (0,1) (1,0) (2,1) (3,0)
  for (int k = 0; k < 5; ++k) EXPECT_EQ(tags[k].item<int>(), want[k]) << k;
  EXPECT_FLOAT_EQ(buf.actions(idx)[1][0].item<float>(), 0.1f);
  EXPECT_FLOAT_EQ(buf.actions(idx)[2][0].item<float>(), 0.0f);
  EXPECT_EQ(buf.Append(TaggedRollout(4, 2)), 5);
  EXPECT_THROW(buf.Append(TaggedRollout(8, 2)), std::length_error);  // 10 + 11 > 20
  EXPECT_EQ(buf.size(), 10);                                         // unchanged by the refusal
}

// Plane 3 lit: the label brakes (acc 0.1 of [0, 1]); dark: it drives (0.9). After cloning, the
// policy's mean acc follows the plane on transitions it has seen.
TEST(CloneBehaviour, LearnsALabelThatABevPlaneDecides) {
  const int T = 16, N = 4;
  RolloutBuffer b(T, N, kC, kH, kW, kM);
  b.bev.zero_();
  b.valid.fill_(1);
  b.expert_mask.fill_(1);
  for (int t = 0; t < T; ++t)
    for (int n = 0; n < N; ++n) {
      const bool lit = (t + n) % 2 == 0;
      if (lit) b.bev[t][n][3].fill_(255);
      b.expert_actions[t][n][0] = lit ? 0.1f : 0.9f;
      b.expert_actions[t][n][1] = 0.5f;
    }
  ImitationBuffer buf(T * N, kC, kH, kW, kM);
  buf.Append(b);
  Learner l;
  int calls = 0;
  const CloningStats st = CloneBehaviour(l.policy, l.opt, buf, 150, 32, 0.5, l.gen, [&](int, double) { ++calls; });
  EXPECT_EQ(st.steps, 150);
  EXPECT_EQ(st.samples, 150 * 32);
  EXPECT_EQ(calls, 150);
  EXPECT_LT(st.last_loss, st.first_loss - 1.0);
  torch::NoGradGuard no_grad;
  const torch::Tensor all = torch::arange(T * N, torch::kLong);
  const PolicyOutput out = l.policy->Forward(buf.bev(all), buf.measurements(all));
  const torch::Tensor mean = out.dist.alpha.select(1, 0) / (out.dist.alpha.select(1, 0) + out.dist.beta.select(1, 0));
  const torch::Tensor lit = buf.actions(all).select(1, 0) < 0.5;
  EXPECT_LT(mean.masked_select(lit).max().item<double>(), 0.4);
  EXPECT_GT(mean.masked_select(~lit).min().item<double>(), 0.6);
}

TEST(CloneBehaviour, AnEmptyBufferChangesNothing) {
  ImitationBuffer buf(4, kC, kH, kW, kM);
  Learner l;
  const std::string before = ParameterHash(*l.policy);
  EXPECT_EQ(CloneBehaviour(l.policy, l.opt, buf, 10, 8, 0.5, l.gen, {}).steps, 0);
  EXPECT_EQ(ParameterHash(*l.policy), before);
}

}  // namespace
}  // namespace sd
