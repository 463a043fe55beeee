// GAE against a hand-computed case, exploration suggestions, the policy network's shapes,
// one PPO update lowering its loss on a fixed batch, checkpoints round-tripping and refusing
// mismatched or damaged files.
#include "rl/ppo_update.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "rl/policy_checkpoint.hpp"
#include "rl/policy_network.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {
namespace {
namespace fs = std::filesystem;

TEST(Gae, MatchesHandComputedCase) {
  RolloutBuffer b(3, 1, 1, 4, 4, 6);
  b.rewards = torch::tensor({1.0f, 2.0f, 3.0f}).reshape({3, 1});
  b.values = torch::tensor({0.5f, 1.0f, 1.5f}).reshape({3, 1});
  b.dones = torch::tensor({0.0f, 1.0f, 0.0f}).reshape({3, 1});  // episode ends after step 1
  const double g = 0.9, l = 0.8;
  b.ComputeGae(torch::tensor({2.0f}), g, l);
  // t=2: delta = 3 + 0.9*2 - 1.5 = 3.3; A2 = 3.3
  // t=1: done: delta = 2 - 1 = 1; A1 = 1
  // t=0: delta = 1 + 0.9*1.0 - 0.5 = 1.4; A0 = 1.4 + 0.9*0.8*1 = 2.12
  EXPECT_NEAR(b.advantages[2][0].item<double>(), 3.3, 1e-5);
  EXPECT_NEAR(b.advantages[1][0].item<double>(), 1.0, 1e-5);
  EXPECT_NEAR(b.advantages[0][0].item<double>(), 2.12, 1e-5);
  EXPECT_NEAR(b.returns[0][0].item<double>(), 2.62, 1e-5);
}

TEST(Exploration, SuggestionsCoverTheLastStepsOfTheEndedEpisodeOnly) {
  RolloutBuffer b(10, 2, 1, 4, 4, 6);
  b.MarkExploration(/*env=*/1, /*t=*/7, /*episode_start=*/3, EpisodeEnd::Deviation, /*horizon=*/100);
  for (int t = 0; t < 10; ++t) {
    const bool in = t >= 3 && t <= 7;
    EXPECT_EQ(b.explore_mask[t][1][0].item<float>(), in ? 1.f : 0.f) << t;
    EXPECT_EQ(b.explore_mask[t][1][1].item<float>(), in ? 1.f : 0.f) << t;
    EXPECT_EQ(b.explore_mask[t][0][0].item<float>(), 0.f);
  }
  EXPECT_FLOAT_EQ(b.explore_alpha[5][1][0].item<float>(), 2.5f);  // deviation: acc Beta(2.5, 1)
  b.MarkExploration(0, 9, 0, EpisodeEnd::Collision, 2);
  EXPECT_EQ(b.explore_mask[7][0][0].item<float>(), 0.f);
  EXPECT_EQ(b.explore_mask[8][0][0].item<float>(), 1.f);
  EXPECT_EQ(b.explore_mask[8][0][1].item<float>(), 0.f);  // collision: acc only
  EXPECT_FLOAT_EQ(b.explore_beta[9][0][0].item<float>(), 1.5f);
  b.MarkExploration(0, 4, 0, EpisodeEnd::Completed, 100);
  EXPECT_EQ(b.explore_mask[4][0][0].item<float>(), 0.f);  // no suggestion for a completed route
}

TEST(RoachPolicy, FlattenWidthFollowsTheInputSize) {
  torch::manual_seed(0);
  RoachPolicy paper(PolicyShape{});
  EXPECT_EQ(paper->flatten_width(), 1024);  // ROACH at 192x192
  PolicyShape small;
  small.height = small.width = 96;
  RoachPolicy cpu(small);
  EXPECT_EQ(cpu->flatten_width(), 256);
  const PolicyOutput out = cpu->Forward(torch::zeros({3, 15, 96, 96}, torch::kUInt8), torch::zeros({3, 6}));
  EXPECT_EQ(out.dist.alpha.sizes(), (std::vector<int64_t>{3, 2}));
  EXPECT_EQ(out.value.sizes(), (std::vector<int64_t>{3}));
  EXPECT_TRUE((out.dist.alpha > 0).all().item<bool>());
  // Beta heads start at alpha = beta = init_concentration (weights ~0.01 gain).
  EXPECT_NEAR(out.dist.alpha.mean().item<double>(), 1.0, 0.05);
  int64_t params = 0;
  for (const auto& p : paper->parameters()) params += p.numel();
  EXPECT_GT(params, 1'000'000);  // SPEC: about 1.5 M
  EXPECT_LT(params, 2'500'000);
}

RolloutBuffer FixedBatch(RoachPolicy& policy, int T, int N) {
  RolloutBuffer b(T, N, 15, 32, 32, 6);
  torch::manual_seed(1);
  b.bev = torch::randint(0, 256, b.bev.sizes(), torch::kUInt8);
  b.measurements = torch::randn(b.measurements.sizes());
  b.actions = torch::rand(b.actions.sizes()).clamp(0.05, 0.95);
  {
    torch::NoGradGuard ng;
    const PolicyOutput out = policy->Forward(b.bev.reshape({T * N, 15, 32, 32}), b.measurements.reshape({T * N, 6}));
    b.log_probs = out.dist.LogProb(b.actions.reshape({T * N, 2})).sum(1).reshape({T, N});
    b.values = out.value.reshape({T, N});
    b.old_alpha = out.dist.alpha.reshape({T, N, 2});
    b.old_beta = out.dist.beta.reshape({T, N, 2});
  }
  b.rewards = torch::randn({T, N});
  b.ComputeGae(torch::zeros({N}), 0.99, 0.9);
  return b;
}

// A small policy (32x32 BEV) with a fixed seed.
RoachPolicy SmallPolicy() {
  torch::manual_seed(0);
  PolicyShape shape;
  shape.height = shape.width = 32;
  return RoachPolicy(shape);
}

TEST(PpoUpdate, LowersTheLossOnAFixedBatch) {
  RoachPolicy policy = SmallPolicy();
  RolloutBuffer b = FixedBatch(policy, 16, 4);
  PpoConfig c;
  c.learning_rate = 3e-4;
  c.batch_size = 64;
  c.epochs = 8;
  c.target_kl = 0;  // no early stop
  torch::optim::Adam opt(policy->parameters(), torch::optim::AdamOptions(c.learning_rate).eps(c.adam_eps));
  const torch::Tensor all = torch::arange(64, torch::kLong);
  const double before = PpoLoss(policy, Gather(b, all), c).total.item<double>();
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const PpoUpdateStats st = PpoUpdate(policy, opt, b, c, gen);
  const double after = PpoLoss(policy, Gather(b, all), c).total.item<double>();
  EXPECT_EQ(st.epochs, 8);
  EXPECT_EQ(st.samples, 8 * 64);
  EXPECT_LT(after, before - 0.05 * std::abs(before));
}

TEST(PpoUpdate, ImitationPullsTheModeTowardsTheLabelsOnlyWhereLabelled) {
  RoachPolicy policy = SmallPolicy();
  RolloutBuffer b = FixedBatch(policy, 16, 4);
  b.expert_actions.select(2, 0).fill_(0.9);  // hard throttle
  b.expert_actions.select(2, 1).fill_(0.3);  // steer left of centre
  b.expert_mask.fill_(1);
  PpoConfig c;
  c.learning_rate = 1e-3;
  c.batch_size = 64;
  c.epochs = 8;
  c.target_kl = 0;
  const torch::Tensor all = torch::arange(64, torch::kLong);
  const PpoMinibatch mb = Gather(b, all);
  auto mode_error = [&](RoachPolicy& p) {
    torch::NoGradGuard ng;
    return (p->Forward(mb.bev, mb.measurements).dist.Mode() - mb.expert_actions).abs().mean().item<double>();
  };
  const double loss_before = PpoLoss(policy, mb, c, 1.0).imitation.item<double>();
  const double error_before = mode_error(policy);
  torch::optim::Adam opt(policy->parameters(), torch::optim::AdamOptions(c.learning_rate).eps(c.adam_eps));
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const PpoUpdateStats st = PpoUpdate(policy, opt, b, c, gen, 1.0);
  EXPECT_LT(st.imitation_loss, loss_before);  // the mean over the update's minibatches
  EXPECT_LT(PpoLoss(policy, mb, c, 1.0).imitation.item<double>(), loss_before - 0.5);
  EXPECT_LT(mode_error(policy), 0.5 * error_before);

  // Unlabelled samples (mask 0) give no imitation term: the update equals one without it.
  RoachPolicy p1 = SmallPolicy(), p2 = SmallPolicy();
  RolloutBuffer b1 = FixedBatch(p1, 16, 4);
  b1.expert_actions.fill_(0.9);  // labels present but masked out
  torch::optim::Adam o1(p1->parameters()), o2(p2->parameters());
  at::Generator g1 = at::make_generator<at::CPUGeneratorImpl>(5), g2 = at::make_generator<at::CPUGeneratorImpl>(5);
  c.epochs = 1;
  const PpoUpdateStats s1 = PpoUpdate(p1, o1, b1, c, g1, 1.0);
  PpoUpdate(p2, o2, b1, c, g2, 0.0);
  EXPECT_EQ(s1.imitation_loss, 0.0);
  EXPECT_EQ(ParameterHash(*p1), ParameterHash(*p2));
}

// Expert-driven envs (policy_mask 0) feed the imitation term only: PPO's terms over a
// minibatch with them equal those over the policy-driven samples alone, even when the expert
// samples' advantages, returns, ratios and exploration marks are extreme; the imitation term
// (and with it the total) changes.
TEST(PpoUpdate, ExpertDrivenSamplesChangeTheImitationTermOnly) {
  torch::manual_seed(0);
  PolicyShape shape;
  shape.height = shape.width = 32;
  shape.init_concentration = 3.0;  // Beta(3, 3): labels near the edge are less likely (uniform: all equal)
  RoachPolicy policy(shape);
  const int T = 16, N = 4;
  RolloutBuffer b = FixedBatch(policy, T, N);
  torch::manual_seed(7);
  b.log_probs += 0.3 * torch::randn(b.log_probs.sizes());  // ratios away from 1, some clipped
  b.old_alpha *= 1.3;                                      // a non-zero KL
  b.expert_actions = torch::rand(b.expert_actions.sizes()).clamp(0.05, 0.95);
  b.expert_mask.fill_(1);
  b.MarkExploration(0, T - 1, 0, EpisodeEnd::Collision, 8);
  b.MarkExploration(3, T - 1, 0, EpisodeEnd::Deviation, 8);
  for (int e : {0, 1}) {  // envs 0 and 1 expert-driven, with values that would dominate PPO's terms
    b.policy_mask.select(1, e).fill_(0);
    b.advantages.select(1, e).fill_(1000);
    b.returns.select(1, e).fill_(-500);
    b.log_probs.select(1, e).fill_(-20);
    b.expert_actions.select(1, e).fill_(0.97);  // labels unlike the policy-driven envs'
  }
  const torch::Tensor all = torch::arange(T * N, torch::kLong);
  const torch::Tensor policy_only = (torch::arange(T, torch::kLong) * N).unsqueeze(1) + torch::tensor({2L, 3L});
  PpoConfig c;
  const PpoLossTerms with = PpoLoss(policy, Gather(b, all), c, 1.0);
  const PpoLossTerms without = PpoLoss(policy, Gather(b, policy_only.reshape({-1})), c, 1.0);
  auto d = [](const torch::Tensor& x) { return x.item<double>(); };
  EXPECT_GT(std::abs(d(without.policy)), 1e-3);  // the terms compared are not trivially zero
  EXPECT_GT(d(without.exploration), 1e-3);
  EXPECT_GT(d(without.kl), 1e-3);
  EXPECT_GT(d(without.clip_fraction), 0.0);
  for (auto term : {&PpoLossTerms::policy, &PpoLossTerms::value, &PpoLossTerms::entropy, &PpoLossTerms::exploration,
                    &PpoLossTerms::kl, &PpoLossTerms::clip_fraction})
    EXPECT_NEAR(d(with.*term), d(without.*term), 1e-5 * (1 + std::abs(d(without.*term))));
  EXPECT_GT(std::abs(d(with.imitation) - d(without.imitation)), 1e-3);  // the expert samples' labels count
  EXPECT_NEAR(d(with.total) - d(without.total), d(with.imitation) - d(without.imitation), 1e-4);
  // Unmasked, the same samples do change PPO's terms.
  b.policy_mask.fill_(1);
  const PpoLossTerms unmasked = PpoLoss(policy, Gather(b, all), c, 1.0);
  EXPECT_GT(std::abs(d(unmasked.value) - d(without.value)), 1.0);
  EXPECT_EQ(d(unmasked.imitation), d(with.imitation));
}

TEST(PpoUpdate, ImitationWeightDecaysLinearlyToZero) {
  PpoConfig c;
  EXPECT_EQ(ImitationCoef(c, 0), 0.0);  // off by default (ROACH)
  c.imitation_coef = 2.0;
  EXPECT_EQ(ImitationCoef(c, 1'000'000), 2.0);  // no decay: constant
  c.imitation_decay_steps = 1000;
  EXPECT_DOUBLE_EQ(ImitationCoef(c, 0), 2.0);
  EXPECT_DOUBLE_EQ(ImitationCoef(c, 250), 1.5);
  EXPECT_DOUBLE_EQ(ImitationCoef(c, 1000), 0.0);
  EXPECT_DOUBLE_EQ(ImitationCoef(c, 5000), 0.0);
}

TEST(PpoUpdate, StopsEpochsWhenKlExceedsTheTarget) {
  RoachPolicy policy = SmallPolicy();
  RolloutBuffer b = FixedBatch(policy, 16, 4);
  PpoConfig c;
  c.learning_rate = 5e-3;  // large steps: the policy moves far in one epoch
  c.batch_size = 16;
  c.epochs = 20;
  c.target_kl = 1e-6;
  torch::optim::Adam opt(policy->parameters(), torch::optim::AdamOptions(c.learning_rate));
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const PpoUpdateStats st = PpoUpdate(policy, opt, b, c, gen);
  EXPECT_TRUE(st.kl_stop);
  EXPECT_EQ(st.epochs, 1);
}

TEST(PpoUpdate, IgnoresInvalidTransitions) {
  RoachPolicy policy = SmallPolicy();
  RolloutBuffer b = FixedBatch(policy, 8, 2);
  b.valid.select(1, 1).fill_(0);  // env 1's episode was dropped
  PpoConfig c;
  c.batch_size = 8;
  c.epochs = 1;
  torch::optim::Adam opt(policy->parameters());
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  EXPECT_EQ(PpoUpdate(policy, opt, b, c, gen).samples, 8);
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sd_ckpt_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CheckpointTest, RoundTripsParametersOptimizerAndMeta) {
  torch::manual_seed(0);
  PolicyShape shape;
  shape.height = shape.width = 32;
  RoachPolicy a(shape);
  torch::optim::Adam opt(a->parameters());
  PolicyCheckpoint ck;
  ck.meta = {{"counters", {{"update", 7}}}};
  const std::string path = (dir_ / "a.pt").string();
  SavePolicyCheckpoint(path, a, &opt, ck);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  torch::manual_seed(99);
  RoachPolicy b(shape);
  EXPECT_NE(ParameterHash(*a), ParameterHash(*b));
  torch::optim::Adam opt_b(b->parameters());
  const PolicyCheckpoint back = LoadPolicyCheckpoint(path, b, &opt_b);
  EXPECT_EQ(ParameterHash(*a), ParameterHash(*b));
  EXPECT_EQ(back.meta["counters"]["update"], 7);
  EXPECT_EQ(ShapeFromJson(back.meta["shape"]), shape);
}

TEST_F(CheckpointTest, RefusesOtherShapeTruncatedAndForeignFiles) {
  PolicyShape shape;
  shape.height = shape.width = 32;
  RoachPolicy a(shape);
  const std::string path = (dir_ / "a.pt").string();
  SavePolicyCheckpoint(path, a, nullptr, {});
  PolicyShape other = shape;
  other.channels = 12;  // e.g. the stop-zone planes switched off
  RoachPolicy b(other);
  const std::string hash_b = ParameterHash(*b);
  try {
    LoadPolicyCheckpoint(path, b);
    FAIL() << "loaded a checkpoint of another shape";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("15x32x32"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("12x32x32"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParameterHash(*b), hash_b);  // untouched
  // Truncated.
  const std::string cut = (dir_ / "cut.pt").string();
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  RoachPolicy c(shape);
  EXPECT_THROW(LoadPolicyCheckpoint(cut, c), ConfigError);
  // A LibTorch archive that is not a sumodrive checkpoint.
  const std::string foreign = (dir_ / "foreign.pt").string();
  {
    torch::serialize::OutputArchive ar;
    ar.write("weights", torch::ones({3}));
    ar.save_to(foreign);
  }
  EXPECT_THROW(LoadPolicyCheckpoint(foreign, c), ConfigError);
  EXPECT_THROW(LoadPolicyCheckpoint((dir_ / "missing.pt").string(), c), ConfigError);
}

}  // namespace
}  // namespace sd
