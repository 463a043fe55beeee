// Observation: what DrivingEnv returns each tick. Buffers are allocated once per env and
// written in place (contiguous, owned by the env, ready for torch::from_blob or numpy).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/sensors.hpp"
#include "perception/perception_stack.hpp"
#include "render/camera/camera_images.hpp"

namespace sd {

// Per channel key (road, lane, route, vehicles, pedestrians, stop_zone) its source
// (gt | off | gt_binary | predicted | heatmap | predicted_binary). Keys follow SPEC.md
// "Observation channel sources".
struct ObservationConfig {
  std::map<std::string, std::string> sources = {{"road", "gt"},     {"lane", "gt"},        {"route", "gt"},
                                                {"vehicles", "gt"}, {"pedestrians", "gt"}, {"stop_zone", "gt"}};
  int height = 192, width = 192;  // px
  // The predicted sources' models, heatmap, localiser and device (observation.models.*,
  // observation.heatmap_sigma_m, observation.localization, observation.device); unused when
  // every source is gt or off.
  PerceptionConfig perception;
};

// The canonical order of the keys in the stacked BEV (SPEC.md channel order).
const std::vector<std::string>& ChannelKeyOrder();

struct Observation {
  std::vector<std::uint8_t> bev;  // (channels, height, width), uint8, channel-first
  int channels = 0, height = 192, width = 192;
  // ROACH's 6 values: throttle, steer, brake, gear/5, vx, vy (ego frame, m/s).
  std::vector<float> measurements = std::vector<float>(6, 0.f);
  GnssReading gnss;
  ImuReading imu;
  double speed = 0;  // m/s, speedometer
  // Camera images (config `cameras:`; empty when disabled). Rendered on the ticks the
  // cameras are due (cameras.every_ticks); `cameras.tick` says which tick they show.
  CameraImages cameras;
};

}  // namespace sd
