// ColorBev: a BGR picture of the 15-plane BEV for humans (videos, debugging): road grey, lane
// markings white (broken grey), route translucent, vehicles blue and pedestrians cyan with
// older history fainter, stop lines red / yellow / green, the ego as a white box.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "render/bev/bev_spec.hpp"

namespace sd {

// `planes` holds bev::kNumPlanes planes of spec.height x spec.width (channel-first).
// Returns a CV_8UC3 image of (height*scale) x (width*scale), nearest-neighbour upscaled.
cv::Mat ColorBev(const std::uint8_t* planes, const BevSpec& spec, int scale = 1);

}  // namespace sd
