#include "perception/bev_network.hpp"

namespace sd {
namespace nn = torch::nn;
namespace F = torch::nn::functional;

nlohmann::json ToJson(const BevNetConfig& c) {
  return {{"classes", c.classes},
          {"input_width", c.input_width},
          {"input_height", c.input_height},
          {"encoder_channels", c.encoder_channels},
          {"blocks_per_stage", c.blocks_per_stage},
          {"coarse_channels", c.coarse_channels},
          {"fine_channels", c.fine_channels},
          {"grid_rows", c.grid.rows},
          {"grid_cols", c.grid.cols},
          {"heights_m", c.grid.heights_m},
          {"decoder_channels", c.decoder_channels},
          {"refine_channels", c.refine_channels}};
}

namespace {

nn::Conv2d Conv(int in, int out, int k, int stride = 1, bool bias = false) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, k).stride(stride).padding(k / 2).bias(bias));
}

nn::Sequential Stage(int in, int out, int blocks) {
  nn::Sequential s;
  s->push_back(BasicBlock(in, out, 2));
  for (int i = 1; i < blocks; ++i) s->push_back(BasicBlock(out, out, 1));
  return s;
}

// Nearest-neighbour upsampling to `like`'s size (as in FPN; its backward is far cheaper on a CPU
// than bilinear's).
torch::Tensor Up(const torch::Tensor& x, const torch::Tensor& like) {
  return F::interpolate(
      x, F::InterpolateFuncOptions().size(std::vector<int64_t>{like.size(2), like.size(3)}).mode(torch::kNearest));
}

}  // namespace

ConvBnReluImpl::ConvBnReluImpl(int in, int out, int kernel, int stride) {
  conv = register_module("conv", Conv(in, out, kernel, stride));
  bn = register_module("bn", nn::BatchNorm2d(out));
}

torch::Tensor ConvBnReluImpl::forward(const torch::Tensor& x) { return torch::relu(bn(conv(x))); }

BasicBlockImpl::BasicBlockImpl(int in, int out, int stride) {
  conv1 = register_module("conv1", Conv(in, out, 3, stride));
  bn1 = register_module("bn1", nn::BatchNorm2d(out));
  conv2 = register_module("conv2", Conv(out, out, 3));
  bn2 = register_module("bn2", nn::BatchNorm2d(out));
  if (stride != 1 || in != out) {
    skip = register_module("skip", Conv(in, out, 1, stride));
    bn_skip = register_module("bn_skip", nn::BatchNorm2d(out));
  }
}

torch::Tensor BasicBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(bn1(conv1(x)));
  y = bn2(conv2(y));
  return torch::relu(y + (skip ? bn_skip(skip(x)) : x));
}

BevNetworkImpl::BevNetworkImpl(const BevNetConfig& c, const CameraRig& rig, const BevSpec& bev)
    : config(c), cameras(static_cast<int>(rig.cameras.size())) {
  const auto& e = c.encoder_channels;
  const auto& d = c.decoder_channels;
  stem = register_module("stem", nn::Sequential(ConvBnRelu(3, e[0], 3, 2)));
  stage4 = register_module("stage4", Stage(e[0], e[1], c.blocks_per_stage));
  stage8 = register_module("stage8", Stage(e[1], e[2], c.blocks_per_stage));
  stage16 = register_module("stage16", Stage(e[2], e[3], c.blocks_per_stage));
  lat16 = register_module("lat16", Conv(e[3], c.coarse_channels, 1, 1, true));
  lat8 = register_module("lat8", Conv(e[2], c.coarse_channels, 1, 1, true));
  lat4 = register_module("lat4", Conv(e[1], c.coarse_channels, 1, 1, true));
  coarse_out = register_module("coarse_out", Conv(c.coarse_channels, c.coarse_channels, 3, 1, true));
  fine_out = register_module("fine_out", Conv(e[0] + c.coarse_channels, c.fine_channels, 1, 1, true));

  const int z = static_cast<int>(c.grid.heights_m.size());
  bev_in =
      register_module("bev_in", nn::Sequential(ConvBnRelu(c.coarse_channels * z, d[0], 1), ConvBnRelu(d[0], d[0], 3)));
  down1 = register_module("down1", nn::Sequential(ConvBnRelu(d[0], d[1], 3, 2), ConvBnRelu(d[1], d[1], 3)));
  down2 = register_module("down2", nn::Sequential(ConvBnRelu(d[1], d[2], 3, 2), ConvBnRelu(d[2], d[2], 3)));
  up2_reduce = register_module("up2_reduce", Conv(d[2], d[1], 1, 1, true));
  up1 = register_module("up1", nn::Sequential(ConvBnRelu(d[1], d[1], 3)));
  up1_reduce = register_module("up1_reduce", Conv(d[1], d[0], 1, 1, true));
  up0 = register_module("up0", nn::Sequential(ConvBnRelu(d[0], d[0], 3)));
  cell_out = register_module("cell_out", Conv(d[0], 8 * 16, 1, 1, true));  // 8 planes at 4 x 4 sub-pixels
  refine = register_module("refine", nn::Sequential(ConvBnRelu(8 + c.fine_channels, c.refine_channels, 3)));
  head = register_module("head", Conv(c.refine_channels, static_cast<int>(c.classes.size()), 1, 1, true));

  // Feature map sizes of the encoder (each stride-2 convolution: out = (in - 1) / 2 + 1).
  auto half = [](int v) { return (v - 1) / 2 + 1; };
  const int w2 = half(c.input_width), h2 = half(c.input_height);
  coarse_lift = MakeLiftingMatrix(rig, bev, c.grid, half(half(w2)), half(half(h2)));
  fine_grid = VoxelGrid{bev.height, bev.width, {0.0}};
  fine_lift = MakeLiftingMatrix(rig, bev, fine_grid, w2, h2);
}

void BevNetworkImpl::to(torch::Device device, bool non_blocking) {
  torch::nn::Module::to(device, non_blocking);
  coarse_lift.weights = coarse_lift.weights.to(device);
  fine_lift.weights = fine_lift.weights.to(device);
}

torch::Tensor BevNetworkImpl::forward(const torch::Tensor& images) {
  const torch::Tensor x2 = stem->forward(images);
  const torch::Tensor x4 = stage4->forward(x2);
  const torch::Tensor x8 = stage8->forward(x4);
  const torch::Tensor x16 = stage16->forward(x8);
  const torch::Tensor p8 = lat8(x8) + Up(lat16(x16), x8);
  const torch::Tensor p4 = lat4(x4) + Up(p8, x4);
  const torch::Tensor coarse = torch::relu(coarse_out(p8));
  const torch::Tensor fine = torch::relu(fine_out(torch::cat({x2, Up(p4, x2)}, 1)));
  if (coarse.size(2) != coarse_lift.feature_height || coarse.size(3) != coarse_lift.feature_width)
    throw std::invalid_argument("BevNetwork: images must be " + std::to_string(config.input_width) + " x " +
                                std::to_string(config.input_height));
  const torch::Tensor b0 = bev_in->forward(LiftToBev(coarse, coarse_lift));
  const torch::Tensor b1 = down1->forward(b0);
  const torch::Tensor b2 = down2->forward(b1);
  const torch::Tensor u1 = up1->forward(b1 + Up(up2_reduce(b2), b1));
  const torch::Tensor u0 = up0->forward(b0 + Up(up1_reduce(u1), b0));
  const torch::Tensor ground = LiftToBev(fine, fine_lift);        // (B, fine, bev.height, bev.width)
  const torch::Tensor cells = F::pixel_shuffle(cell_out(u0), 4);  // (B, 8, 4 rows, 4 cols)
  return head(refine->forward(torch::cat({cells, ground}, 1)));
}

}  // namespace sd
