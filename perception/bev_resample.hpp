// BEV geometry changes for the BEV segmentation model: a model predicts at its own geometry
// (BevSpec size and px/m, recorded in its checkpoint), trains on a dataset's finer labels
// downsampled exactly, and its planes are resampled to an env's geometry when both cover the
// same metres. Frames: ROACH's BEV (BevSpec: forward up, ego at ego_col, ego_row()); pixel
// centres at integers, so a pixel's metric position is (index - ego index) / px_per_m.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "render/bev/bev_spec.hpp"

namespace sd {

// True when `a` and `b` cover the same area around the ego: the same width and height in
// metres and the ego at the same metric place, each to within one pixel of the coarser spec.
bool SameBevCoverage(const BevSpec& a, const BevSpec& b);

// "96x96 px at 2.5 px/m (38.4 m)": for messages.
std::string DescribeBevGeometry(const BevSpec& s);

// Exact label downsampling by an integer `factor` (dataset px per model px): labels (B, C,
// H, W), values 0 or 1, -> (B, C, H / factor, W / factor). Rule: a line class (`line[c]`, the
// lane markings, a few px wide) is present in a cell when any of its factor x factor pixels is;
// an area class (road, vehicle, pedestrian) when at least half of them are.
torch::Tensor DownsampleBevLabels(const torch::Tensor& labels, int factor, const std::vector<bool>& line);

// Nearest-neighbour resampling of planes (N, C, from.height, from.width), any dtype, to `to`'s
// pixel grid: each output pixel takes the input pixel nearest its metric position (clamped to
// the edge). The identity when the geometries are equal. Requires SameBevCoverage.
torch::Tensor ResampleBevPlanes(const torch::Tensor& planes, const BevSpec& from, const BevSpec& to);

}  // namespace sd
