#include "rl/gradient_sync.hpp"

#include <vector>

#include "core/fnv_hash.hpp"

namespace sd {

void AverageGradients(GradientSync& sync, RoachPolicy& policy) {
  if (sync.ranks() <= 1) return;
  torch::NoGradGuard no_grad;
  const std::vector<torch::Tensor> params = policy->parameters();
  std::vector<torch::Tensor> flat_parts;
  for (const torch::Tensor& p : params)
    flat_parts.push_back(
        (p.grad().defined() ? p.grad() : torch::zeros_like(p)).reshape({-1}).to(torch::kCPU, torch::kFloat32));
  torch::Tensor flat = torch::cat(flat_parts, 0).contiguous();
  sync.AllReduceSum(std::span<float>(flat.data_ptr<float>(), static_cast<std::size_t>(flat.numel())));
  flat.div_(static_cast<double>(sync.ranks()));
  int64_t at = 0;
  for (const torch::Tensor& p : params) {
    const torch::Tensor mean = flat.slice(0, at, at + p.numel()).view(p.sizes()).to(p.device(), p.scalar_type());
    if (p.grad().defined())
      p.mutable_grad().copy_(mean);
    else
      p.mutable_grad() = mean.clone();
    at += p.numel();
  }
}

std::uint64_t ParameterHash(RoachPolicy& policy) {
  std::uint64_t h = kParameterHashBasis;
  for (const torch::Tensor& p : policy->parameters()) {
    const torch::Tensor c = p.detach().to(torch::kCPU).contiguous();
    h = Fnv1a(h, c.data_ptr(), static_cast<std::size_t>(c.nbytes()));
  }
  return h;
}

std::uint64_t RankSeed(std::uint64_t seed, int rank) {
  return rank == 0 ? seed : seed ^ (0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(rank));
}

}  // namespace sd
