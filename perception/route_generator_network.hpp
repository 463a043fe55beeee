// RouteNetImpl: the desired-route generator's network (RouteTask's module, route_generator.hpp).
// Encoder levels (level 0 at bev_size / input_stride px, each next one half the size), tokens of
// the last level + positional embedding -> self-attention -> cross-attention to the waypoint
// tokens -> decoder back up through the levels (upsample, add the skip, conv) -> logits of the
// route channel (bev_size x bev_size, RouteBevSpec's geometry). Waypoints and token positions: ego frame
// (x forward, y left), m, divided by RouteConfig::target_scale_m before their Fourier code.
// Torch-heavy: include only from perception implementation files.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "perception/route_generator_config.hpp"

namespace sd {
namespace route_net {

// conv + batch norm + ReLU.
struct ConvBnImpl : torch::nn::Module {
  ConvBnImpl(int in, int out, int k, int stride = 1);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv;
  torch::nn::BatchNorm2d bn;
};
TORCH_MODULE(ConvBn);

// Two ConvBn, the first with `stride`.
struct DoubleConvImpl : torch::nn::Module {
  DoubleConvImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  ConvBn a, b;
};
TORCH_MODULE(DoubleConv);

// Multi-head scaled dot-product attention, batch first: (N, L, d) queries, (N, S, d) keys/values.
struct AttentionImpl : torch::nn::Module {
  AttentionImpl(int d, int n_heads);
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& key, const torch::Tensor& value);
  int heads;
  torch::nn::Linear q, k, v, o;
};
TORCH_MODULE(Attention);

// Pre-norm transformer block: x += Attention(LN(x) + pos, memory); x += FFN(LN(x)). Self-attention
// when `memory` is undefined (keys = queries, values = LN(x)).
struct BlockImpl : torch::nn::Module {
  BlockImpl(int d, int heads);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& pos, const torch::Tensor& memory);
  torch::nn::LayerNorm ln1;
  Attention attn;
  torch::nn::LayerNorm ln2;
  torch::nn::Sequential ffn;
};
TORCH_MODULE(Block);

}  // namespace route_net

class RouteNetImpl : public torch::nn::Module {
 public:
  explicit RouteNetImpl(const RouteConfig& c);

  // planes (N, 2, S, S) 0/1, targets (N, 5, 2) m -> logits (N, 1, S, S); S = bev_size.
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& targets);

 private:
  // (g*g, 2) ego-frame (x forward, y left) metres of each token cell's centre, row-major, for
  // cells of stride_px pixels of `spec`'s channel.
  static torch::Tensor TokenCoordinates(const BevSpec& spec, int grid, int stride_px);
  // (N, 5, 2) m -> (N, 5, kWaypointFeatures): Fourier features of the scaled position (the same
  // as the tokens' positional code), bearing cos/sin, log(1 + range / scale), one-hot index.
  torch::Tensor WaypointFeatures(const torch::Tensor& targets) const;

  RouteConfig c_;
  std::vector<route_net::DoubleConv> encoder_, decoder_;
  std::vector<torch::nn::Conv2d> reduce_;
  torch::nn::Conv2d token_proj_{nullptr}, head_{nullptr};
  torch::nn::Linear bev_pos_{nullptr};
  torch::nn::Sequential waypoint_mlp_{nullptr};
  std::vector<route_net::Block> self_, cross_;
};

}  // namespace sd
