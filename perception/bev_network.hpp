// BevNetwork: the SimpleBEV-style segmentation network, CPU-sized. Per camera a ResNet-like
// image encoder (BasicBlocks, one stage per stride 4, 8, 16) with a small feature pyramid gives
// a coarse map (stride 8) and a fine map (stride 2). The coarse map is lifted (bev_lifting) into
// a voxel grid at several heights over BEV cells of 4 x 4 pixels, averaged over the cameras that
// see each voxel, heights folded into channels, and decoded by a U-Net over the cells; the fine
// map is lifted on the ground plane at every BEV pixel. The decoded cells, each predicting its
// 4 x 4 pixels (pixel shuffle) of the full BEV (192 x 192), and the fine ground features meet in a last convolution and
// one logit plane per class, in ROACH's frame (forward up).
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "perception/bev_lifting.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {

struct BevNetConfig {
  std::vector<std::string> classes = {"road", "lane"};   // road | lane | vehicle | pedestrian
  int input_width = 224, input_height = 112;             // px, camera images resized to this
  std::vector<int> encoder_channels = {16, 24, 48, 96};  // stem (stride 2), strides 4, 8, 16
  int blocks_per_stage = 1;
  int coarse_channels = 32;                      // lifted per height from the stride-8 map
  int fine_channels = 16;                        // lifted on the ground plane, per BEV pixel, from the stride-2 map
  VoxelGrid grid{48, 48, {0.0, 0.5, 1.0, 1.5}};  // BEV cells (a quarter of the BEV size) and heights
  std::vector<int> decoder_channels = {32, 64, 128};  // U-Net widths at cells / 1, / 2, / 4
  int refine_channels = 12;                           // the last convolution at full BEV resolution
};

nlohmann::json ToJson(const BevNetConfig& c);

struct ConvBnReluImpl : torch::nn::Module {
  ConvBnReluImpl(int in, int out, int kernel, int stride = 1);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(ConvBnRelu);

struct BasicBlockImpl : torch::nn::Module {
  BasicBlockImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, skip{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn_skip{nullptr};
};
TORCH_MODULE(BasicBlock);

struct BevNetworkImpl : torch::nn::Module {
  // `rig`: the cameras the network sees (their intrinsics at native size); the grid must be a
  // quarter of `bev`'s size.
  BevNetworkImpl(const BevNetConfig& config, const CameraRig& rig, const BevSpec& bev);
  // Moves the lifting matrices along with the parameters.
  using torch::nn::Module::to;
  void to(torch::Device device, bool non_blocking = false) override;
  // images: (B * cameras, 3, input_height, input_width) normalised; returns logits
  // (B, classes, bev.height, bev.width).
  torch::Tensor forward(const torch::Tensor& images);

  BevNetConfig config;
  int cameras = 0;
  VoxelGrid fine_grid;
  torch::nn::Sequential stem{nullptr}, stage4{nullptr}, stage8{nullptr}, stage16{nullptr};
  torch::nn::Conv2d lat16{nullptr}, lat8{nullptr}, lat4{nullptr}, coarse_out{nullptr}, fine_out{nullptr};
  torch::nn::Sequential bev_in{nullptr}, down1{nullptr}, down2{nullptr}, up1{nullptr}, up0{nullptr};
  torch::nn::Conv2d up2_reduce{nullptr}, up1_reduce{nullptr}, cell_out{nullptr}, head{nullptr};
  torch::nn::Sequential refine{nullptr};
  LiftingMatrix coarse_lift, fine_lift;  // fixed by the rig and the feature map sizes
};
TORCH_MODULE(BevNetwork);

}  // namespace sd
