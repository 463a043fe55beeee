// RoachPolicy: ROACH's actor-critic on the BEV (SPEC.md "PPO"): six convolutions with ReLU
// (15->8 k5 s2, 8->16 k5 s2, 16->32 k5 s2, 32->64 k3 s2, 64->128 k3 s2, 128->256 k3 s1),
// flatten; measurements 6->256->256; concatenate -> 512 -> 256 (the shared encoder); policy
// head 256->256->256 -> Beta(alpha, beta) per action dim with alpha, beta = softplus(Linear);
// value head 256->256->256->1. The input width (channels, size, measurement count) comes from
// the observation config; the flatten width follows from the BEV size (1024 at 192x192). A
// convolution whose input is smaller than its kernel (small BEVs, e.g. 96x96) gets just enough
// zero padding to produce one output cell. Orthogonal initialisation as ROACH (sqrt 2 for
// hidden layers, 0.01 for the Beta heads, 1 for the value output).
#pragma once

#include <torch/torch.h>

#include <array>
#include <cstdint>
#include <string>

#include "rl/beta_distribution.hpp"

namespace sd {

struct PolicyShape {
  int channels = 15, height = 192, width = 192;  // BEV planes, px
  int measurements = 6;                          // measurement vector length
  int actions = 2;                               // (acc, steer)
  // softplus^-1 of this is the Beta heads' initial bias: alpha = beta = this at the start.
  double init_concentration = 1.0;
  bool operator==(const PolicyShape&) const = default;
  std::string Describe() const;  // "15x192x192 BEV, 6 measurements, 2 actions"
};

struct PolicyOutput {
  BetaDistribution dist;  // over [0, 1]; action = 2 x - 1
  torch::Tensor value;    // (batch)
};

class RoachPolicyImpl : public torch::nn::Module {
 public:
  explicit RoachPolicyImpl(PolicyShape shape);
  // bev: (B, C, H, W) uint8 or float in [0, 255]; measurements: (B, M) float.
  PolicyOutput Forward(const torch::Tensor& bev, const torch::Tensor& measurements);
  torch::Tensor Value(const torch::Tensor& bev, const torch::Tensor& measurements);
  const PolicyShape& shape() const { return shape_; }
  int flatten_width() const { return flatten_; }

 private:
  torch::Tensor Encode(const torch::Tensor& bev, const torch::Tensor& measurements);
  PolicyShape shape_;
  int flatten_ = 0;
  torch::nn::Sequential cnn_{nullptr}, state_{nullptr}, joint_{nullptr}, policy_{nullptr}, value_{nullptr};
  torch::nn::Linear alpha_{nullptr}, beta_{nullptr};
};
TORCH_MODULE(RoachPolicy);

struct Observation;
// The policy's deterministic action (Beta mode mapped to [-1, 1]) for one observation.
std::array<double, 2> PolicyModeAction(RoachPolicy& policy, const Observation& obs);

// A stable hash of every parameter's bytes (FNV-1a): equal hashes = identical networks.
// The parameter hashes' FNV-1a start value (ParameterHash here and in gradient_sync.hpp): one
// digit short of kFnv1aBasis since they were first written, kept so that logged params_hash
// values stay comparable across versions.
inline constexpr std::uint64_t kParameterHashBasis = 1469598103934665603ull;
std::string ParameterHash(torch::nn::Module& module);

}  // namespace sd
