#include "perception/efficientnet_b0.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sd {
namespace nn = torch::nn;

const std::vector<MBConvStage>& EfficientNetB0Stages() {
  static const std::vector<MBConvStage> stages = {
      {1, 3, 1, 16, 1},  {6, 3, 2, 24, 2},  {6, 5, 2, 40, 2},  {6, 3, 2, 80, 3},
      {6, 5, 1, 112, 3}, {6, 5, 2, 192, 4}, {6, 3, 1, 320, 1},
  };
  return stages;
}

int RoundChannels(double channels, double width_multiplier) {
  constexpr int kDivisor = 8;
  const double v = channels * width_multiplier;
  int rounded = std::max(kDivisor, static_cast<int>(v + kDivisor / 2.0) / kDivisor * kDivisor);
  if (rounded < 0.9 * v) rounded += kDivisor;
  return rounded;
}

int RoundRepeats(int repeats, double depth_multiplier) {
  return static_cast<int>(std::ceil(repeats * depth_multiplier - 1e-9));
}

namespace {

// Conv (no bias) + batch norm (+ SiLU): the unit every part of the network is built from.
nn::Sequential ConvBn(int in, int out, int kernel, int stride, int groups, bool activation) {
  nn::Sequential s;
  s->push_back(
      "conv",
      nn::Conv2d(
          nn::Conv2dOptions(in, out, kernel).stride(stride).padding((kernel - 1) / 2).groups(groups).bias(false)));
  s->push_back("bn", nn::BatchNorm2d(out));
  if (activation) s->push_back("act", nn::SiLU());
  return s;
}

// Squeeze-excitation: global pool -> 1x1 reduce + SiLU -> 1x1 expand + sigmoid -> channel gate.
class SqueezeExcitationImpl : public nn::Module {
 public:
  SqueezeExcitationImpl(int channels, int squeeze)
      : reduce_(register_module("reduce", nn::Conv2d(nn::Conv2dOptions(channels, squeeze, 1)))),
        expand_(register_module("expand", nn::Conv2d(nn::Conv2dOptions(squeeze, channels, 1)))) {}

  torch::Tensor forward(const torch::Tensor& x) {
    torch::Tensor s = x.mean({2, 3}, /*keepdim=*/true);
    s = torch::sigmoid(expand_(torch::silu(reduce_(s))));
    return x * s;
  }

 private:
  nn::Conv2d reduce_, expand_;
};
TORCH_MODULE(SqueezeExcitation);

// MBConv: [expand 1x1] -> depthwise kxk -> squeeze-excitation -> project 1x1 (no activation),
// with a residual (and stochastic depth) when the stride is 1 and channels are kept.
class MBConvImpl : public nn::Module {
 public:
  MBConvImpl(int in, int out, int expand_ratio, int kernel, int stride, double drop)
      : residual_(stride == 1 && in == out), drop_(drop) {
    const int mid = in * expand_ratio;
    if (expand_ratio != 1) expand_ = register_module("expand", ConvBn(in, mid, 1, 1, 1, true));
    depthwise_ = register_module("depthwise", ConvBn(mid, mid, kernel, stride, mid, true));
    se_ = register_module("se", SqueezeExcitation(mid, std::max(1, in / 4)));
    project_ = register_module("project", ConvBn(mid, out, 1, 1, 1, false));
  }

  torch::Tensor forward(torch::Tensor x) {
    torch::Tensor y = expand_ ? expand_->forward(x) : x;
    y = project_->forward(se_(depthwise_->forward(y)));
    if (!residual_) return y;
    if (is_training() && drop_ > 0) {
      // Per-sample drop of the residual branch, survivors rescaled (torch's generator).
      const double keep = 1.0 - drop_;
      torch::Tensor mask = torch::empty({y.size(0), 1, 1, 1}, y.options()).bernoulli_(keep);
      y = y * mask / keep;
    }
    return y + x;
  }

 private:
  bool residual_;
  double drop_;
  nn::Sequential expand_{nullptr}, depthwise_{nullptr}, project_{nullptr};
  SqueezeExcitation se_{nullptr};
};
TORCH_MODULE(MBConv);

}  // namespace

EfficientNetImpl::EfficientNetImpl(const EfficientNetConfig& config) : config_(config) {
  if (config.num_outputs < 1 || !(config.width_multiplier > 0) || !(config.depth_multiplier > 0) ||
      !(config.dropout >= 0 && config.dropout < 1) || !(config.stochastic_depth >= 0 && config.stochastic_depth < 1))
    throw std::invalid_argument(
        "EfficientNet: num_outputs >= 1, multipliers > 0, dropout and stochastic depth in [0, 1)");
  const double w = config.width_multiplier;
  const int stem_channels = RoundChannels(32, w);
  stem_ = register_module("stem", ConvBn(3, stem_channels, 3, 2, 1, true));

  int total = 0;
  for (const MBConvStage& s : EfficientNetB0Stages()) total += RoundRepeats(s.repeats, config.depth_multiplier);
  blocks_ = nn::Sequential();
  int in = stem_channels, index = 0;
  for (const MBConvStage& s : EfficientNetB0Stages()) {
    const int out = RoundChannels(s.channels, w);
    const int repeats = RoundRepeats(s.repeats, config.depth_multiplier);
    for (int r = 0; r < repeats; ++r, ++index) {
      const double drop = config.stochastic_depth * index / total;
      blocks_->push_back(MBConv(in, out, s.expand_ratio, s.kernel, r == 0 ? s.stride : 1, drop));
      in = out;
    }
  }
  register_module("blocks", blocks_);

  head_channels_ = RoundChannels(1280, w);
  head_ = register_module("head", ConvBn(in, head_channels_, 1, 1, 1, true));
  dropout_ = register_module("dropout", nn::Dropout(config.dropout));
  classifier_ = register_module("classifier", nn::Linear(head_channels_, config.num_outputs));

  // Initialisation as published: convs He-normal (fan out), batch norm identity, linear small.
  for (auto& m : modules(/*include_self=*/false)) {
    if (auto* conv = m->as<nn::Conv2d>()) {
      nn::init::kaiming_normal_(conv->weight, 0.0, torch::kFanOut, torch::kReLU);
      if (conv->bias.defined()) nn::init::zeros_(conv->bias);
    } else if (auto* bn = m->as<nn::BatchNorm2d>()) {
      nn::init::ones_(bn->weight);
      nn::init::zeros_(bn->bias);
    }
  }
  const double range = 1.0 / std::sqrt(static_cast<double>(head_channels_));
  nn::init::uniform_(classifier_->weight, -range, range);
  nn::init::zeros_(classifier_->bias);
}

torch::Tensor EfficientNetImpl::Features(torch::Tensor x) {
  if (x.dim() != 4 || x.size(1) != 3)
    throw std::invalid_argument("EfficientNet: expected (B, 3, H, W), got " + std::to_string(x.dim()) + " dims");
  // Channels-last: oneDNN's depthwise convolutions are much faster in NHWC (measured 1.5x per
  // training step on 2 CPU threads); the convolutions keep the layout from the input on.
  x = x.contiguous(torch::MemoryFormat::ChannelsLast);
  x = head_->forward(blocks_->forward(stem_->forward(x)));
  return x.mean({2, 3});
}

torch::Tensor EfficientNetImpl::forward(torch::Tensor x) { return classifier_(dropout_(Features(x))); }

}  // namespace sd
