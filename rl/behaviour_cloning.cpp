#include "rl/behaviour_cloning.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sd {

ImitationBuffer::ImitationBuffer(long capacity, int channels, int height, int width, int measurements)
    : bev_(torch::empty({capacity, channels, height, width}, torch::kUInt8)),
      meas_(torch::empty({capacity, measurements}, torch::kFloat32)),
      actions_(torch::empty({capacity, 2}, torch::kFloat32)) {}

long ImitationBuffer::Append(const RolloutBuffer& r) {
  auto flat = [](const torch::Tensor& x) { return FlattenSteps(x.to(torch::kCPU)); };
  const torch::Tensor keep = ((flat(r.valid) * flat(r.expert_mask)) > 0).nonzero().squeeze(1);
  const long n = keep.size(0);
  if (size_ + n > capacity())
    throw std::length_error("ImitationBuffer: " + std::to_string(size_ + n) + " transitions exceed its capacity " +
                            std::to_string(capacity()));
  bev_.slice(0, size_, size_ + n).copy_(flat(r.bev).index_select(0, keep));
  meas_.slice(0, size_, size_ + n).copy_(flat(r.measurements).index_select(0, keep));
  actions_.slice(0, size_, size_ + n).copy_(flat(r.expert_actions).index_select(0, keep));
  size_ += n;
  return n;
}

CloningStats CloneBehaviour(RoachPolicy& policy, torch::optim::Adam& optimizer, const ImitationBuffer& data, int steps,
                            int batch, double max_grad_norm, at::Generator& gen,
                            const std::function<void(int, double)>& progress) {
  CloningStats st;
  if (data.size() == 0 || steps <= 0) return st;
  const torch::Device device = policy->parameters().front().device();
  const long bs = std::min<long>(batch, data.size());
  const int window = std::min(50, steps);
  for (int k = 0; k < steps; ++k) {
    const torch::Tensor idx = torch::randint(data.size(), {bs}, gen, torch::kLong);
    const PolicyOutput out = policy->Forward(data.bev(idx).to(device), data.measurements(idx).to(device));
    const torch::Tensor loss = -out.dist.LogProb(data.actions(idx).to(device)).sum(1).mean();
    optimizer.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(policy->parameters(), max_grad_norm);
    optimizer.step();
    const double l = loss.item<double>();
    if (k < window) st.first_loss += l / window;
    if (k >= steps - window) st.last_loss += l / window;
    ++st.steps;
    st.samples += bs;
    if (progress) progress(k + 1, l);
  }
  return st;
}

}  // namespace sd
