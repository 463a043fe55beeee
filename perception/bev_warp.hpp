// WarpBevPlane: moves a BEV plane (BevSpec geometry, uint8) predicted at one estimated ego pose
// into the BEV of another (both map frame, m / rad), as the predicted channels do with the last
// camera prediction and with their history.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {

// Nearest-neighbour warp of one BEV plane (spec geometry) seen from pose `from` into the BEV
// of pose `to` (map frame); pixels that come from outside the source plane are 0. A copy when
// the poses are equal.
void WarpBevPlane(const BevSpec& spec, const std::uint8_t* src, const Pose2& from, const Pose2& to, std::uint8_t* dst);

}  // namespace sd
