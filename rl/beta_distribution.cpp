#include "rl/beta_distribution.hpp"

namespace sd {

torch::Tensor LogBetaFunction(const torch::Tensor& a, const torch::Tensor& b) {
  return torch::lgamma(a) + torch::lgamma(b) - torch::lgamma(a + b);
}

torch::Tensor BetaDistribution::LogProb(const torch::Tensor& x) const {
  const double eps = 1e-6;
  const torch::Tensor xc = x.clamp(eps, 1.0 - eps);
  return (alpha - 1) * torch::log(xc) + (beta - 1) * torch::log1p(-xc) - LogBetaFunction(alpha, beta);
}

torch::Tensor BetaDistribution::Entropy() const {
  return LogBetaFunction(alpha, beta) - (alpha - 1) * torch::digamma(alpha) - (beta - 1) * torch::digamma(beta) +
         (alpha + beta - 2) * torch::digamma(alpha + beta);
}

torch::Tensor BetaDistribution::Mean() const { return alpha / (alpha + beta); }

torch::Tensor BetaDistribution::Mode() const {
  const torch::Tensor a_gt = alpha > 1, b_gt = beta > 1;
  const torch::Tensor interior = (alpha - 1) / (alpha + beta - 2).clamp_min(1e-12);
  torch::Tensor mode = Mean();
  mode = torch::where(a_gt.logical_not() & b_gt, torch::zeros_like(mode), mode);
  mode = torch::where(a_gt & b_gt.logical_not(), torch::ones_like(mode), mode);
  mode = torch::where(a_gt & b_gt, interior, mode);
  return mode;
}

torch::Tensor BetaDistribution::Sample(at::Generator& gen) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor a = alpha.detach().to(torch::kCPU, torch::kDouble);
  const torch::Tensor b = beta.detach().to(torch::kCPU, torch::kDouble);
  const torch::Tensor ga = at::_standard_gamma(a, gen);
  const torch::Tensor gb = at::_standard_gamma(b, gen);
  return (ga / (ga + gb).clamp_min(1e-300)).to(alpha.scalar_type());
}

torch::Tensor BetaKl(const BetaDistribution& p, const BetaDistribution& q) {
  const torch::Tensor& a1 = p.alpha;
  const torch::Tensor& b1 = p.beta;
  const torch::Tensor& a2 = q.alpha;
  const torch::Tensor& b2 = q.beta;
  return LogBetaFunction(a2, b2) - LogBetaFunction(a1, b1) + (a1 - a2) * torch::digamma(a1) +
         (b1 - b2) * torch::digamma(b1) + (a2 - a1 + b2 - b1) * torch::digamma(a1 + b1);
}

}  // namespace sd
