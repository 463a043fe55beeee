// Observation: what DrivingEnv returns each tick. Buffers are allocated once per env and
// written in place (contiguous, owned by the env, ready for torch::from_blob or numpy).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/channel_key.hpp"
#include "core/sensors.hpp"
#include "perception/perception_stack.hpp"
#include "render/camera/camera_images.hpp"

namespace sd {

// Per channel key its source (SPEC.md "Observation channel sources"); a key missing from the
// map is gt. Keys iterate in the stacked BEV's order.
struct ObservationConfig {
  std::map<ChannelKey, SourceKind> sources = {
      {ChannelKey::Road, SourceKind::Gt},        {ChannelKey::Route, SourceKind::Gt},
      {ChannelKey::Lane, SourceKind::Gt},        {ChannelKey::Vehicles, SourceKind::Gt},
      {ChannelKey::Pedestrians, SourceKind::Gt}, {ChannelKey::StopZone, SourceKind::Gt}};
  SourceKind source(ChannelKey key) const {
    auto it = sources.find(key);
    return it == sources.end() ? SourceKind::Gt : it->second;
  }
  int height = 192, width = 192;  // px
  // ROACH's measurements start with the last applied throttle, steer and brake. false: those
  // three are 0, so a policy cloned from the autopilot cannot copy the autopilot's previous
  // action instead of reading the BEV (the "copycat" shortcut of behaviour cloning).
  bool previous_action = true;
  // The predicted sources' models, heatmap, localiser and device (observation.models.*,
  // observation.heatmap_sigma_m, observation.localization, observation.device); unused when
  // every source is gt or off.
  PerceptionConfig perception;
};

struct Observation {
  std::vector<std::uint8_t> bev;  // (channels, height, width), uint8, channel-first
  int channels = 0, height = 192, width = 192;
  // ROACH's 6 values: throttle, steer, brake (0 without previous_action), gear/5, vx, vy (ego
  // frame, m/s), then with
  // stop_zone: measurement_binary a 7th, 1 when the ego is affected by a red light, else 0.
  std::vector<float> measurements = std::vector<float>(6, 0.f);
  GnssReading gnss;
  ImuReading imu;
  double speed = 0;  // m/s, speedometer
  // Camera images (config `cameras:`; empty when disabled). Rendered on the ticks the
  // cameras are due (cameras.every_ticks); `cameras.tick` says which tick they show.
  CameraImages cameras;
};

}  // namespace sd
