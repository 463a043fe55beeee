// Behaviour cloning of the autopilot before PPO (PpoConfig::pretrain_updates / pretrain_steps):
// ImitationBuffer keeps the labelled transitions of the pretraining rollouts (the autopilot
// driving every env), and CloneBehaviour fits the policy's Beta to the autopilot's actions on
// them: minibatches drawn with replacement, loss -log pi(a_autopilot | s) (the imitation
// term of PpoLoss without PPO's terms), gradient clipping and the run's Adam. The value head
// is not trained here (it gets no gradient); PPO's first updates fit it.
#pragma once

#include <torch/torch.h>

#include <functional>

#include "rl/policy_network.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {

class ImitationBuffer {
 public:
  // Room for `capacity` transitions of a (channels, height, width) uint8 BEV and `measurements`
  // floats each (allocated up front: capacity x (C H W + 4 M + 8) bytes).
  ImitationBuffer(long capacity, int channels, int height, int width, int measurements);
  // Appends the rollout's valid, labelled transitions (valid and expert_mask both 1), time-major;
  // returns how many. Throws std::length_error when they do not fit.
  long Append(const RolloutBuffer& r);
  long size() const { return size_; }
  long capacity() const { return bev_.size(0); }
  // The transitions at `idx` (a long tensor of indices below size()).
  torch::Tensor bev(const torch::Tensor& idx) const { return bev_.index_select(0, idx); }
  torch::Tensor measurements(const torch::Tensor& idx) const { return meas_.index_select(0, idx); }
  torch::Tensor actions(const torch::Tensor& idx) const { return actions_.index_select(0, idx); }

 private:
  torch::Tensor bev_, meas_, actions_;  // (capacity, C, H, W) uint8; (capacity, M); (capacity, 2) in [0, 1]
  long size_ = 0;
};

struct CloningStats {
  int steps = 0;
  long samples = 0;
  double first_loss = 0, last_loss = 0;  // mean -log pi(a_autopilot) of the first and of the last 50 steps
};

// `steps` minibatches of `batch` transitions of `data` (indices from `gen`), each an Adam step
// on the imitation loss after clipping the gradient norm to `max_grad_norm`. `progress` (may be
// empty) is called after every step with (step, loss).
CloningStats CloneBehaviour(RoachPolicy& policy, torch::optim::Adam& optimizer, const ImitationBuffer& data, int steps,
                            int batch, double max_grad_norm, at::Generator& gen,
                            const std::function<void(int, double)>& progress);

}  // namespace sd
