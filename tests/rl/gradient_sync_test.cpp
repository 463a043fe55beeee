// DD-PPO's reductions (rl/gradient_sync.hpp) inside PpoUpdate: two learner replicas, each in
// its own thread with half of a rollout and a GradientSync that sums over the two threads,
// take the same steps as one learner on the whole rollout with the minibatch of both. With
// one minibatch per epoch (batch_size = a replica's samples) the union of the replicas'
// minibatches is the one learner's minibatch, so the only difference is float summation order:
// parameters agree to 1e-5 after three updates, and the two replicas agree bit for bit.
#include "rl/gradient_sync.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <barrier>
#include <thread>
#include <vector>

#include "rl/ppo_update.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {
namespace {

// Two threads as two ranks: each reduction is summed through a shared slot per rank.
class TwoThreadSync final : public GradientSync {
 public:
  struct Shared {
    std::barrier<> meet{2};
    std::vector<double> slot[2];
  };
  TwoThreadSync(Shared& shared, int rank) : s_(shared), rank_(rank) {}
  int rank() const override { return rank_; }
  int ranks() const override { return 2; }
  void AllReduceSum(std::span<float> v) override {
    std::vector<double> d(v.begin(), v.end());
    Sum(d, false);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(d[i]);
  }
  void AllReduceSum(std::span<double> v) override {
    std::vector<double> d(v.begin(), v.end());
    Sum(d, false);
    std::copy(d.begin(), d.end(), v.begin());
  }
  double MinOverRanks(double x) override {
    std::vector<double> d = {x};
    Sum(d, true);
    return d[0];
  }
  void CheckSame(std::uint64_t hash) override {
    std::vector<double> d = {static_cast<double>(hash % (1ULL << 52))};
    std::vector<double> mine = d;
    Sum(d, true);
    if (d[0] != mine[0]) throw std::runtime_error("hash differs");
  }

 private:
  void Sum(std::vector<double>& d, bool min) {
    s_.slot[rank_] = d;
    s_.meet.arrive_and_wait();
    const std::vector<double>& o = s_.slot[1 - rank_];
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = min ? std::min(d[i], o[i]) : d[i] + o[i];
    s_.meet.arrive_and_wait();
  }
  Shared& s_;
  int rank_;
};

const PolicyShape kShape{3, 48, 48, 6};

// A synthetic rollout of T x N transitions (generator `seed`).
RolloutBuffer SyntheticRollout(int T, int N, int seed) {
  torch::manual_seed(seed);
  RolloutBuffer b(T, N, kShape.channels, kShape.height, kShape.width, kShape.measurements);
  b.bev = torch::randint(0, 255, b.bev.sizes()).to(torch::kUInt8);
  b.measurements = torch::rand(b.measurements.sizes());
  b.actions = 0.05 + 0.9 * torch::rand(b.actions.sizes());
  b.log_probs = torch::randn(b.log_probs.sizes()) * 0.1;
  b.values = torch::randn(b.values.sizes());
  b.old_alpha = 1 + torch::rand(b.old_alpha.sizes());
  b.old_beta = 1 + torch::rand(b.old_beta.sizes());
  b.valid = torch::ones(b.valid.sizes());
  b.advantages = torch::randn(b.advantages.sizes());
  b.returns = torch::randn(b.returns.sizes());
  return b;
}

// Envs [from, from + n) of `b` as a rollout of its own.
RolloutBuffer Envs(const RolloutBuffer& b, int from, int n) {
  RolloutBuffer r(b.n_steps, n, kShape.channels, kShape.height, kShape.width, kShape.measurements);
  for (torch::Tensor RolloutBuffer::*f :
       {&RolloutBuffer::bev, &RolloutBuffer::measurements, &RolloutBuffer::actions, &RolloutBuffer::log_probs,
        &RolloutBuffer::values, &RolloutBuffer::old_alpha, &RolloutBuffer::old_beta, &RolloutBuffer::valid,
        &RolloutBuffer::advantages, &RolloutBuffer::returns, &RolloutBuffer::explore_alpha,
        &RolloutBuffer::explore_beta, &RolloutBuffer::explore_mask, &RolloutBuffer::expert_actions,
        &RolloutBuffer::expert_mask})
    r.*f = (b.*f).slice(1, from, from + n).clone();
  return r;
}

struct Learner {
  RoachPolicy policy;
  torch::optim::Adam adam;
  at::Generator gen;
  explicit Learner(int gen_seed)
      : policy((torch::manual_seed(7), RoachPolicy(kShape))),
        adam(policy->parameters(), torch::optim::AdamOptions(1e-3).eps(1e-5)),
        gen(at::make_generator<at::CPUGeneratorImpl>(gen_seed)) {}
};

TEST(GradientSync, TwoReplicasTakeTheStepsOfOneLearnerOnTheirRolloutsTogether) {
  torch::set_num_threads(1);
  PpoConfig c;
  c.epochs = 2;
  c.target_kl = 0;  // the KL stop is reduced too, but would make the comparison depend on it
  const int T = 8, per_rank = 2;
  Learner one(1), a(2), b(3);
  TwoThreadSync::Shared shared;
  TwoThreadSync sync_a(shared, 0), sync_b(shared, 1);
  for (int update = 0; update < 3; ++update) {
    RolloutBuffer whole = SyntheticRollout(T, 2 * per_rank, 100 + update);
    RolloutBuffer half_a = Envs(whole, 0, per_rank), half_b = Envs(whole, per_rank, per_rank);
    PpoConfig c_one = c, c_rank = c;
    c_one.batch_size = T * 2 * per_rank;
    c_rank.batch_size = T * per_rank;
    PpoUpdate(one.policy, one.adam, whole, c_one, one.gen);
    std::thread tb([&] { PpoUpdate(b.policy, b.adam, half_b, c_rank, b.gen, 0.0, &sync_b); });
    PpoUpdate(a.policy, a.adam, half_a, c_rank, a.gen, 0.0, &sync_a);
    tb.join();
    EXPECT_EQ(ParameterHash(a.policy), ParameterHash(b.policy)) << "update " << update;
  }
  const auto pa = a.policy->parameters(), po = one.policy->parameters();
  double max_diff = 0, max_step = 0;
  torch::manual_seed(7);
  const RoachPolicy init(kShape);
  const auto pi = init->parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    max_diff = std::max(max_diff, (pa[i] - po[i]).abs().max().item<double>());
    max_step = std::max(max_step, (po[i] - pi[i]).abs().max().item<double>());
  }
  EXPECT_GT(max_step, 1e-3);  // it learned: three Adam steps of 1e-3 moved the parameters
  EXPECT_LT(max_diff, 1e-5) << "max |replica - one learner| over the parameters";
}

TEST(GradientSync, OneProcessLeavesGradientsAsTheyAre) {
  torch::manual_seed(1);
  RoachPolicy p(kShape);
  for (auto& t : p->parameters()) t.mutable_grad() = torch::ones_like(t);
  GradientSync none;
  AverageGradients(none, p);
  for (auto& t : p->parameters()) EXPECT_TRUE(torch::equal(t.grad(), torch::ones_like(t)));
  EXPECT_EQ(RankSeed(42, 0), 42u);
  EXPECT_NE(RankSeed(42, 1), RankSeed(42, 2));
}

}  // namespace
}  // namespace sd
