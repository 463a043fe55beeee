#include "rl/policy_network.hpp"

#include <cmath>
#include <cstdio>

#include "core/fnv_hash.hpp"
#include "rl/observation.hpp"

namespace sd {

std::string PolicyShape::Describe() const {
  return std::to_string(channels) + "x" + std::to_string(height) + "x" + std::to_string(width) + " BEV, " +
         std::to_string(measurements) + " measurements, " + std::to_string(actions) + " actions";
}

namespace {

struct ConvSpec {
  int out, kernel, stride;
};
constexpr ConvSpec kConvs[] = {{8, 5, 2}, {16, 5, 2}, {32, 5, 2}, {64, 3, 2}, {128, 3, 2}, {256, 3, 1}};

void InitOrthogonal(torch::nn::Module& m, double gain) {
  torch::NoGradGuard no_grad;
  for (auto& child : m.modules(/*include_self=*/true)) {
    if (auto* l = child->as<torch::nn::Linear>()) {
      torch::nn::init::orthogonal_(l->weight, gain);
      torch::nn::init::zeros_(l->bias);
    } else if (auto* c = child->as<torch::nn::Conv2d>()) {
      torch::nn::init::orthogonal_(c->weight, gain);
      torch::nn::init::zeros_(c->bias);
    }
  }
}

// In place: every layer before a ReLU (convolution, linear) keeps its input, not its output,
// for the backward pass, so the activation can overwrite its input (one buffer less per layer).
torch::nn::ReLU Relu() { return torch::nn::ReLU(torch::nn::ReLUOptions(/*inplace=*/true)); }

}  // namespace

RoachPolicyImpl::RoachPolicyImpl(PolicyShape shape) : shape_(shape) {
  cnn_ = torch::nn::Sequential();
  int in = shape.channels, h = shape.height, w = shape.width;
  for (const ConvSpec& c : kConvs) {
    const int ph = h < c.kernel ? (c.kernel - h + 1) / 2 : 0;
    const int pw = w < c.kernel ? (c.kernel - w + 1) / 2 : 0;
    cnn_->push_back(torch::nn::Conv2d(
        torch::nn::Conv2dOptions(in, c.out, c.kernel).stride(c.stride).padding(torch::ExpandingArray<2>({ph, pw}))));
    cnn_->push_back(Relu());
    h = (h + 2 * ph - c.kernel) / c.stride + 1;
    w = (w + 2 * pw - c.kernel) / c.stride + 1;
    in = c.out;
  }
  cnn_->push_back(torch::nn::Flatten());
  flatten_ = in * h * w;
  state_ =
      torch::nn::Sequential(torch::nn::Linear(shape.measurements, 256), Relu(), torch::nn::Linear(256, 256), Relu());
  joint_ = torch::nn::Sequential(torch::nn::Linear(flatten_ + 256, 512), Relu(), torch::nn::Linear(512, 256), Relu());
  policy_ = torch::nn::Sequential(torch::nn::Linear(256, 256), Relu(), torch::nn::Linear(256, 256), Relu());
  value_ = torch::nn::Sequential(torch::nn::Linear(256, 256), Relu(), torch::nn::Linear(256, 256), Relu(),
                                 torch::nn::Linear(256, 1));
  alpha_ = torch::nn::Linear(256, shape.actions);
  beta_ = torch::nn::Linear(256, shape.actions);
  register_module("cnn", cnn_);
  register_module("state", state_);
  register_module("joint", joint_);
  register_module("policy", policy_);
  register_module("value", value_);
  register_module("alpha", alpha_);
  register_module("beta", beta_);

  const double g = std::sqrt(2.0);
  InitOrthogonal(*cnn_, g);
  InitOrthogonal(*state_, g);
  InitOrthogonal(*joint_, g);
  InitOrthogonal(*policy_, g);
  InitOrthogonal(*value_, g);
  InitOrthogonal(*alpha_, 0.01);
  InitOrthogonal(*beta_, 0.01);
  {
    torch::NoGradGuard no_grad;
    auto last = value_->ptr(value_->size() - 1);
    InitOrthogonal(*last, 1.0);
    const double c = shape.init_concentration;
    const double bias = c > 20 ? c : std::log(std::expm1(c));  // softplus^-1
    alpha_->bias.fill_(bias);
    beta_->bias.fill_(bias);
  }
}

torch::Tensor RoachPolicyImpl::Encode(const torch::Tensor& bev, const torch::Tensor& measurements) {
  // One pass to float in channels-last order (oneDNN's convolutions then reorder no
  // activations, forward or backward; the layout changes no value). The 1/255 scale is folded
  // into the first convolution's weight: conv(x / 255, W) = conv(x, W / 255), a pass less.
  const torch::Tensor x =
      bev.to(torch::kFloat32, /*non_blocking=*/false, /*copy=*/false, torch::MemoryFormat::ChannelsLast);
  auto layer = cnn_->begin();
  const auto& first = *layer->get<torch::nn::Conv2d>();
  const auto& padding = c10::get<torch::ExpandingArray<2>>(first.options.padding());
  torch::Tensor f = torch::conv2d(x, first.weight * (1.0 / 255.0), first.bias, *first.options.stride(), *padding);
  for (++layer; layer != cnn_->end(); ++layer) f = layer->forward(f);
  const torch::Tensor s = state_->forward(measurements.to(torch::kFloat32));
  return joint_->forward(torch::cat({f, s}, 1));
}

PolicyOutput RoachPolicyImpl::Forward(const torch::Tensor& bev, const torch::Tensor& measurements) {
  const torch::Tensor z = Encode(bev, measurements);
  const torch::Tensor p = policy_->forward(z);
  PolicyOutput out;
  out.dist.alpha = torch::nn::functional::softplus(alpha_->forward(p)) + 1e-4;
  out.dist.beta = torch::nn::functional::softplus(beta_->forward(p)) + 1e-4;
  out.value = value_->forward(z).squeeze(1);
  return out;
}

torch::Tensor RoachPolicyImpl::Value(const torch::Tensor& bev, const torch::Tensor& measurements) {
  return value_->forward(Encode(bev, measurements)).squeeze(1);
}

std::array<double, 2> PolicyModeAction(RoachPolicy& policy, const Observation& obs) {
  torch::NoGradGuard no_grad;
  const torch::Tensor bev = torch::from_blob(const_cast<std::uint8_t*>(obs.bev.data()),
                                             {1, obs.channels, obs.height, obs.width}, torch::kUInt8);
  const torch::Tensor m = torch::from_blob(const_cast<float*>(obs.measurements.data()),
                                           {1, static_cast<long>(obs.measurements.size())}, torch::kFloat32);
  const torch::Device device = policy->parameters().front().device();
  const PolicyOutput out = policy->Forward(bev.to(device), m.to(device));
  const torch::Tensor a = (out.dist.Mode() * 2 - 1).to(torch::kCPU);
  return {a[0][0].item<double>(), a[0][1].item<double>()};
}

std::string ParameterHash(torch::nn::Module& module) {
  std::uint64_t h = kParameterHashBasis;
  for (const auto& p : module.named_parameters(/*recurse=*/true)) {
    const torch::Tensor t = p.value().detach().to(torch::kCPU).contiguous();
    h = Fnv1a(h, t.data_ptr(), t.numel() * t.element_size());
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace sd
