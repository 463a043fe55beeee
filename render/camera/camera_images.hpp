// CameraImages: one render of the whole rig, as contiguous buffers owned by the caller (the
// env's observation), written in place each time the cameras are due:
//   rgb      (count, height, width, 3) uint8, rows top to bottom, RGB order
//   depth    (count, height, width) float, m along each optical axis (+inf where sky), if enabled
//   semantic (count, height, width) uint8 semantic::k* classes, if enabled
// Camera k is the rig's k-th camera.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sd {

struct CameraImages {
  int count = 0, height = 0, width = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  std::vector<std::uint8_t> semantic;
  std::int64_t tick = -1;  // co-simulation tick of the last render (-1 never)

  std::size_t pixels() const { return static_cast<std::size_t>(height) * width; }
  const std::uint8_t* rgb_of(int camera) const { return rgb.data() + camera * pixels() * 3; }
  const std::uint8_t* semantic_of(int camera) const { return semantic.data() + camera * pixels(); }
  const float* depth_of(int camera) const { return depth.data() + camera * pixels(); }
};

}  // namespace sd
