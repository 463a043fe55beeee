// BetaDistribution: an independent Beta(alpha, beta) per action dimension on [0, 1], the
// policy distribution of ROACH (SPEC.md "Action"). Tensors are (batch, dims); every method
// is elementwise, so callers sum over dims for a joint log-probability. LibTorch has no
// distributions in C++; the closed forms are written out here with lgamma / digamma.
#pragma once

#include <torch/torch.h>

namespace sd {

struct BetaDistribution {
  torch::Tensor alpha, beta;  // > 0, same shape

  torch::Tensor LogProb(const torch::Tensor& x) const;  // x in [0, 1] (clamped away from the edges)
  torch::Tensor Entropy() const;
  torch::Tensor Mean() const;
  // ROACH's deterministic action: (a-1)/(a+b-2) when a, b > 1; 0 when only b > 1; 1 when only
  // a > 1; the mean otherwise.
  torch::Tensor Mode() const;
  // One draw per element as g_a / (g_a + g_b), g ~ Gamma; drawn on the CPU from `gen`.
  torch::Tensor Sample(at::Generator& gen) const;
};

// KL(p || q), elementwise.
torch::Tensor BetaKl(const BetaDistribution& p, const BetaDistribution& q);

// log B(a, b) = lgamma(a) + lgamma(b) - lgamma(a + b).
torch::Tensor LogBetaFunction(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace sd
