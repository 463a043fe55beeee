// RenderTargetHeatmap: the paper's "target heatmap" route channel: the next target waypoint
// (ego frame, x forward / y left, m) drawn as a Gaussian of std `sigma_m` (m) into one uint8
// BEV plane with BevSpec's geometry (value 255 * exp(-d^2 / (2 sigma^2)), d in m from the peak).
#pragma once

#include <cstdint>

#include "render/bev/bev_spec.hpp"

namespace sd {

// Default std of the Gaussian (m): 10 px at 5 px/m, close to the privileged route's 3.2 m width.
constexpr double kDefaultTargetHeatmapSigma = 2.0;

// Float BEV pixel (x = col, y = row; pixel centres at integers) of an ego-frame point.
cv::Point2f EgoToBevPixel(const BevSpec& spec, double x_ego, double y_ego);

// Where the peak goes: the target's pixel when it lies inside the plane (pixel centres from 0
// to width-1 / height-1); otherwise the point where the ray from the ego towards the target
// leaves the plane, so the heading to the target survives (a target behind the ego peaks on the
// bottom edge, one far to the left on the left edge). A target at the ego stays at the ego.
cv::Point2f TargetHeatmapPeak(const BevSpec& spec, double x_ego, double y_ego);

// Overwrites `plane` (spec.height x spec.width, row-major) with the Gaussian around
// TargetHeatmapPeak, rounded to the nearest integer (so 0 beyond about 3.5 sigma). A
// non-finite target or sigma_m <= 0 leaves the plane all zeros.
void RenderTargetHeatmap(const BevSpec& spec, double x_ego, double y_ego, double sigma_m, std::uint8_t* plane);

}  // namespace sd
