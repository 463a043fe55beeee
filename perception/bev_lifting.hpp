// BEV lifting (SimpleBEV, Harley et al. 2022): every cell of a 3-D voxel grid in the ego frame is
// projected into each camera with the rig's intrinsics and extrinsics, the camera's feature map
// is sampled bilinearly there (grid_sampler), and the samples are averaged over the cameras that
// see the voxel (masked mean); the heights are then folded into channels. Frames: the grid's
// rows and columns are ROACH's BEV (BevSpec: forward = up, ego left = left, ego box centre at
// col ego_col, ego_from_bottom px above the bottom edge), heights z in metres above the ground.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "render/bev/bev_spec.hpp"
#include "render/camera/camera_rig.hpp"

namespace sd {

// A voxel grid over the BEV's area: `rows` x `cols` cells (the BEV downsampled by
// bev.height / rows) at heights `heights_m`.
struct VoxelGrid {
  int rows = 96, cols = 96;
  std::vector<double> heights_m = {0.0, 0.5, 1.0, 1.5};
};

// Ego-frame centre (x forward, y left, m) of cell (row, col) of `grid` over `bev`.
Eigen::Vector2d VoxelCellCentre(const BevSpec& bev, const VoxelGrid& grid, int row, int col);

// The lifting as one fixed sparse linear map from the cameras' feature maps to the voxels:
// row z * rows * cols + r * cols + c (height z, BEV cell r, c), column k * h * w + y * w + x
// (camera k's feature pixel x, y). Each voxel gets the bilinear weights (grid_sample's
// convention: align_corners = false, zero outside the image) of its projection into every
// camera that sees it (in front of the lens, inside the image), divided by the number of those
// cameras: a masked mean. A sparse matrix product is ~20x cheaper on a CPU than grid_sample.
struct LiftingMatrix {
  torch::Tensor weights;  // sparse COO (Z * rows * cols, cameras * h * w), float
  int cameras = 0, feature_height = 0, feature_width = 0;
  VoxelGrid grid;
};
// `feature_width` x `feature_height`: the size of the feature map of each camera's image (the
// image's field of view, any resolution).
LiftingMatrix MakeLiftingMatrix(const CameraRig& rig, const BevSpec& bev, const VoxelGrid& grid, int feature_width,
                                int feature_height);

// features: (B * cameras, C, h, w), camera-major within each sample (sample b's camera k at
// b * cameras + k). Returns (B, C * Z, rows, cols): the masked mean over cameras, heights folded
// into channels (channel z * C + c).
torch::Tensor LiftToBev(const torch::Tensor& features, const LiftingMatrix& lifting);

}  // namespace sd
