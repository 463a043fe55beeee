// EfficientNet (Tan & Le 2019), B0 by default: an image classifier backbone of MBConv blocks
// with squeeze-excitation, SiLU and batch norm, scaled by width/depth multipliers (1.0/1.0 = B0,
// about 4.0 M parameters with one output). Input (B, 3, H, W) float, any H, W >= 32; output
// (B, num_outputs) logits. The network of the stop-zone classifier (stop_classifier.hpp).
#pragma once

#include <torch/torch.h>

#include <vector>

namespace sd {

struct EfficientNetConfig {
  int num_outputs = 1;
  double width_multiplier = 1.0;  // channels of every conv scaled, rounded to multiples of 8
  double depth_multiplier = 1.0;  // repeats of every stage scaled, rounded up
  double dropout = 0.2;           // before the final linear layer
  double stochastic_depth = 0.0;  // drop probability of the last residual block (linear from 0); 0 = off
};

// One stage of the B0 table: MBConv blocks with the same kernel and output channels; the
// first block of the stage has `stride`, the others stride 1.
struct MBConvStage {
  int expand_ratio, kernel, stride, channels, repeats;
};
// The published B0 stages: (1,3,1,16,1) (6,3,2,24,2) (6,5,2,40,2) (6,3,2,80,3) (6,5,1,112,3)
// (6,5,2,192,4) (6,3,1,320,1).
const std::vector<MBConvStage>& EfficientNetB0Stages();

// Channel rounding as published: `channels * width` to the nearest multiple of 8, at least 8,
// and never below 90 % of the unrounded value.
int RoundChannels(double channels, double width_multiplier);
// Stage repeats: ceil(repeats * depth).
int RoundRepeats(int repeats, double depth_multiplier);

class EfficientNetImpl : public torch::nn::Module {
 public:
  explicit EfficientNetImpl(const EfficientNetConfig& config = {});

  // (B, 3, H, W) -> (B, num_outputs) logits.
  torch::Tensor forward(torch::Tensor x);
  // (B, 3, H, W) -> (B, head channels) pooled features (before dropout and the linear layer).
  torch::Tensor Features(torch::Tensor x);

  const EfficientNetConfig& config() const { return config_; }
  int head_channels() const { return head_channels_; }
  int blocks() const { return static_cast<int>(blocks_->size()); }

 private:
  EfficientNetConfig config_;
  int head_channels_ = 0;
  torch::nn::Sequential stem_{nullptr}, blocks_{nullptr}, head_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
  torch::nn::Linear classifier_{nullptr};
};
TORCH_MODULE(EfficientNet);

}  // namespace sd
