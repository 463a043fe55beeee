#include "perception/route_generator_network.hpp"

#include <cmath>

#include "perception/dataset/dataset_frame.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {
namespace F = torch::nn::functional;

namespace {

constexpr int kFourierBands = 5;  // sin/cos at pi * 2^k, k = 0..4, of coordinates / target_scale_m
constexpr int kFourierDims = 2 + 4 * kFourierBands;
constexpr int kWaypointFeatures = kFourierDims + 3 + kDatasetTargets;  // + bearing cos/sin, log range, index

// (..., 2) scaled coordinates -> (..., kFourierDims): the coordinates, then sin and cos of each band.
torch::Tensor Fourier(const torch::Tensor& uv) {
  std::vector<torch::Tensor> parts = {uv};
  for (int k = 0; k < kFourierBands; ++k) {
    const torch::Tensor a = uv * (M_PI * std::pow(2.0, k));
    parts.push_back(torch::sin(a));
    parts.push_back(torch::cos(a));
  }
  return torch::cat(parts, -1);
}

torch::nn::Conv2d Conv(int in, int out, int k, int stride = 1) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(k / 2).bias(false));
}

}  // namespace

namespace route_net {

ConvBnImpl::ConvBnImpl(int in, int out, int k, int stride)
    : conv(register_module("conv", Conv(in, out, k, stride))), bn(register_module("bn", torch::nn::BatchNorm2d(out))) {}
torch::Tensor ConvBnImpl::forward(const torch::Tensor& x) { return torch::relu(bn(conv(x))); }

DoubleConvImpl::DoubleConvImpl(int in, int out, int stride)
    : a(register_module("a", ConvBn(in, out, 3, stride))), b(register_module("b", ConvBn(out, out, 3))) {}
torch::Tensor DoubleConvImpl::forward(const torch::Tensor& x) { return b(a(x)); }

AttentionImpl::AttentionImpl(int d, int n_heads)
    : heads(n_heads),
      q(register_module("q", torch::nn::Linear(d, d))),
      k(register_module("k", torch::nn::Linear(d, d))),
      v(register_module("v", torch::nn::Linear(d, d))),
      o(register_module("o", torch::nn::Linear(d, d))) {}

torch::Tensor AttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& key, const torch::Tensor& value) {
  const auto n = query.size(0), l = query.size(1), s = key.size(1), d = query.size(2), dh = d / heads;
  auto split = [&](const torch::Tensor& t, std::int64_t len) { return t.view({n, len, heads, dh}).transpose(1, 2); };
  // The 1/sqrt(dh) scale goes on the queries: cheaper than on the (L x S) scores.
  const torch::Tensor qh = split(q(query) * (1.0 / std::sqrt(double(dh))), l), kh = split(k(key), s),
                      vh = split(v(value), s);
  const torch::Tensor w = torch::softmax(torch::matmul(qh, kh.transpose(-2, -1)), -1);
  return o(torch::matmul(w, vh).transpose(1, 2).reshape({n, l, d}));
}

BlockImpl::BlockImpl(int d, int heads)
    : ln1(register_module("ln1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})))),
      attn(register_module("attn", Attention(d, heads))),
      ln2(register_module("ln2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})))),
      ffn(register_module(
          "ffn", torch::nn::Sequential(torch::nn::Linear(d, 2 * d), torch::nn::GELU(), torch::nn::Linear(2 * d, d)))) {}

torch::Tensor BlockImpl::forward(torch::Tensor x, const torch::Tensor& pos, const torch::Tensor& memory) {
  const torch::Tensor h = ln1(x);
  const torch::Tensor qk = h + pos;
  x = x + (memory.defined() ? attn(qk, memory, memory) : attn(qk, qk, h));
  return x + ffn->forward(ln2(x));
}

}  // namespace route_net

using route_net::Block;
using route_net::DoubleConv;

RouteNetImpl::RouteNetImpl(const RouteConfig& c) : c_(c) {
  const int levels = static_cast<int>(c.channels.size());
  int in = 2;
  for (int i = 0; i < levels; ++i) {
    const int ch = c.channels[i];
    encoder_.push_back(register_module("enc" + std::to_string(i), DoubleConv(in, ch, i == 0 ? 1 : 2)));
    in = ch;
  }
  token_proj_ = register_module("token_proj", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, c.d_model, 1)));
  bev_pos_ = register_module("bev_pos", torch::nn::Linear(kFourierDims, c.d_model));
  waypoint_mlp_ = register_module(
      "waypoint_mlp", torch::nn::Sequential(torch::nn::Linear(kWaypointFeatures, c.d_model), torch::nn::GELU(),
                                            torch::nn::Linear(c.d_model, c.d_model), torch::nn::GELU(),
                                            torch::nn::Linear(c.d_model, c.d_model)));
  for (int i = 0; i < c.self_layers; ++i)
    self_.push_back(register_module("self" + std::to_string(i), Block(c.d_model, c.heads)));
  for (int i = 0; i < c.cross_layers; ++i)
    cross_.push_back(register_module("cross" + std::to_string(i), Block(c.d_model, c.heads)));
  int up = c.d_model;
  for (int i = levels - 2; i >= 0; --i) {
    const int ch = c.channels[i];
    reduce_.push_back(register_module("reduce" + std::to_string(i), Conv(up, ch, 1)));
    decoder_.push_back(register_module("dec" + std::to_string(i), DoubleConv(ch, ch, 1)));
    up = ch;
  }
  head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(up, 1, 1)));
  const int grid = c.bev_size / c.input_stride >> (levels - 1);
  register_buffer("token_xy", TokenCoordinates(RouteBevSpec(c), grid, c.bev_size / grid));
}

torch::Tensor RouteNetImpl::forward(torch::Tensor x, const torch::Tensor& targets) {
  if (c_.input_stride > 1) x = F::avg_pool2d(x, F::AvgPool2dFuncOptions(c_.input_stride));
  std::vector<torch::Tensor> skips;
  for (auto& level : encoder_) {
    x = level->forward(x);
    skips.push_back(x);
  }
  x = token_proj_(x);
  const auto n = x.size(0), d = x.size(1), g = x.size(2);
  torch::Tensor tokens = x.flatten(2).transpose(1, 2);  // (N, g*g, d)
  const torch::Tensor pos = bev_pos_(Fourier(named_buffers()["token_xy"] / c_.target_scale_m)).unsqueeze(0);
  tokens = tokens + pos;
  for (auto& b : self_) tokens = b->forward(tokens, pos, torch::Tensor());
  const torch::Tensor wp = waypoint_mlp_->forward(WaypointFeatures(targets));
  for (auto& b : cross_) tokens = b->forward(tokens, pos, wp);
  x = tokens.transpose(1, 2).reshape({n, d, g, g});
  for (std::size_t i = 0; i < decoder_.size(); ++i) {
    const torch::Tensor& skip = skips[skips.size() - 2 - i];
    x = F::interpolate(reduce_[i](x), F::InterpolateFuncOptions()
                                          .size(std::vector<std::int64_t>{skip.size(2), skip.size(3)})
                                          .mode(torch::kBilinear)
                                          .align_corners(false));
    x = decoder_[i]->forward(x + skip);
  }
  x = head_(x);
  if (x.size(2) != c_.bev_size)
    x = F::interpolate(x, F::InterpolateFuncOptions()
                              .size(std::vector<std::int64_t>{c_.bev_size, c_.bev_size})
                              .mode(torch::kBilinear)
                              .align_corners(false));
  return x;
}

torch::Tensor RouteNetImpl::TokenCoordinates(const BevSpec& spec, int grid, int stride_px) {
  torch::Tensor xy = torch::empty({grid * grid, 2});
  auto a = xy.accessor<float, 2>();
  for (int r = 0; r < grid; ++r)
    for (int c = 0; c < grid; ++c) {
      const double row = (r + 0.5) * stride_px - 0.5, col = (c + 0.5) * stride_px - 0.5;
      a[r * grid + c][0] = static_cast<float>((spec.ego_row() - row) / spec.pixels_per_meter);
      a[r * grid + c][1] = static_cast<float>((spec.ego_col - col) / spec.pixels_per_meter);
    }
  return xy;
}

torch::Tensor RouteNetImpl::WaypointFeatures(const torch::Tensor& targets) const {
  const torch::Tensor uv = targets / c_.target_scale_m;
  const torch::Tensor range = uv.norm(2, -1, true);
  const torch::Tensor bearing = torch::atan2(uv.select(-1, 1), uv.select(-1, 0)).unsqueeze(-1);
  const torch::Tensor index =
      torch::eye(kDatasetTargets, targets.options()).unsqueeze(0).expand({targets.size(0), -1, -1});
  return torch::cat({Fourier(uv), torch::cos(bearing), torch::sin(bearing), torch::log1p(range), index}, -1);
}

}  // namespace sd
