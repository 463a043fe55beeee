// DatasetFrame and EpisodeMeta: one record of the driving dataset (one 10 Hz tick of the
// autopilot's driving) and what is constant over one episode file. docs/dataset.md gives the
// on-disk layout of each field; units are SI, angles rad, positions map frame (x east,
// y north), ego frame x forward / y left.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sd {

// Number of next sparse route targets stored per frame (the route predictor's input).
constexpr int kDatasetTargets = 5;

// Light state of the next signal on the route (`light_state`).
enum class DatasetLight : std::uint8_t { None = 0, Green = 1, Yellow = 2, Red = 3 };
// Which action the triangular perturbation offsets on this frame (`perturbation`).
enum class PerturbationKind : std::uint8_t { None = 0, Steer = 1, Acc = 2 };

struct DatasetFrame {
  // Identity (town and episode come from the file's attributes).
  std::string town;
  int episode = -1;
  std::int64_t tick = 0;  // co-simulation tick since the episode's reset (0.1 s each)
  // One JPEG per camera, rig order (EpisodeMeta::camera_names).
  std::vector<std::vector<std::uint8_t>> jpeg;
  // Privileged BEV, (planes, height, width) uint8 channel-first (SPEC.md's 15-plane layout).
  std::vector<std::uint8_t> bev;
  std::array<float, 6> measurements{};  // ROACH: throttle, steer, brake, gear/5, vx, vy (m/s)
  std::array<double, 3> gnss{};         // lat, lon (deg WGS84), altitude (m), with noise
  std::array<double, 5> imu{};          // accel x, y, z (m/s^2, ego), gyro z (rad/s), compass (rad CCW from east)
  double speed = 0;                     // m/s, speedometer
  std::array<double, 3> pose{};         // true ego pose: x, y (m, map frame, box centre), yaw (rad CCW from +x)
  std::array<double, 3> velocity{};     // true vx, vy (m/s, ego frame), yaw rate (rad/s)
  // Sparse GNSS targets of the route: index of the next one not yet reached, then the next
  // kDatasetTargets (padded with the last): lat/lon (deg), ego frame x/y (m), command.
  std::int32_t target_index = 0;
  std::array<double, 2 * kDatasetTargets> target_gnss{};
  std::array<float, 2 * kDatasetTargets> target_ego{};
  std::array<std::uint8_t, kDatasetTargets> target_command{};  // RouteCommand: 0 follow, 1 left, 2 right, 3 straight
  std::uint8_t red_light = 0;      // 1: the ego is affected by a red light (SPEC.md; the stop classifier's label)
  std::uint8_t light_state = 0;    // DatasetLight of the next signal on the route
  float light_distance = -1;       // m from the front bumper to that signal's stop line, -1 none
  std::array<float, 6> weather{};  // sun altitude, sun azimuth (rad), cloudiness, precipitation, wetness, fog [0, 1]
  std::array<float, 2> action{};   // applied (acc, steer) in [-1, 1] (expert + perturbation)
  std::array<float, 2> expert_action{};  // the autopilot's own (acc, steer)
  std::uint8_t perturbation = 0;         // PerturbationKind active on this frame
};

struct EpisodeMeta {
  int format_version = 1;
  int episode = -1;     // index in the collection, from 0
  std::string town;     // e.g. town01
  std::string network;  // .net.xml file name
  std::uint64_t collection_seed = 0;
  std::uint64_t episode_seed = 0;     // seed of the env, traffic, sensors, autopilot and weather
  std::string split = "train";        // train | validation
  std::string route;                  // route id
  std::string route_edges;            // SUMO edge ids, space separated
  int vehicles = 0, pedestrians = 0;  // background population of the episode
  std::string weather_preset;         // start of the dynamic weather
  std::string config;                 // the collect config file's text
  std::string config_name;
  double dt = 0.1;  // s per tick
  // Cameras and BEV geometry.
  std::vector<std::string> camera_names;
  int camera_width = 0, camera_height = 0;
  // The rig as JSON text (CameraRigToJson, perception/camera_rig_json.hpp): mounting, yaw,
  // pitch, FOV and size of each camera. Empty in files written before it was recorded.
  std::string camera_rig;
  int bev_planes = 15, bev_height = 192, bev_width = 192;
  double bev_pixels_per_meter = 5.0;
  // Route geometry (per episode, not per frame).
  std::vector<std::array<double, 2>> target_xy, target_latlon;  // m map frame; deg
  std::vector<double> target_s;                                 // m along the route
  std::vector<std::uint8_t> target_command;
  std::vector<std::array<double, 3>> waypoints;  // dense 1 m route: x, y (m), yaw (rad)
  // Written when the episode is finished.
  std::int64_t frames = 0;
  bool truncated = false;  // the collection's size was reached inside this episode
  std::string end;         // how the episode ended: completed, collision, ..., max_length, truncated
  std::int64_t red_light_frames = 0;
};

}  // namespace sd
