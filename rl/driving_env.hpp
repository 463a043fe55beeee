// DrivingEnv: one ego car in one SUMO town, stepped by the co-simulation clock (dt 0.1 s),
// with Gymnasium semantics: Reset(seed, route) -> observation; Step(action) -> observation,
// reward, terminated, truncated, info. The observation is composed from ChannelSources
// (one per SPEC.md key, chosen in config) plus ROACH's measurement vector.
//
// One tick, in this fixed order (StepControl's body is this list of calls):
//   1-2 ApplyControl: apply control, integrate the ego's dynamics
//   3-5 StepTraffic: push the ego into SUMO, step SUMO (dt s), read actors and signals
//       AdvanceClock: the integer tick count, and the weather drift at its time
//   6   RunMonitors: collisions, lights, route, blocked, timeout
//   7-8 BuildObservation: sensors (GNSS, IMU, speed; the cameras when due), then the channels
//   9   ScoreStep: reward, info, terminated/truncated
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/channel_source.hpp"
#include "core/dynamic_weather.hpp"
#include "core/episode_monitor.hpp"
#include "core/sensors.hpp"
#include "core/traffic_sim.hpp"
#include "core/vehicle_dynamics.hpp"
#include "core/weather_presets.hpp"
#include "render/bev/bev_rasterizer.hpp"
#include "render/camera/camera_config.hpp"
#include "rl/observation.hpp"
#include "rl/roach_reward.hpp"

namespace sd {

class CameraRenderer;
class PerceptionStack;
class PredictorRunner;

// ROACH's measurement vector: throttle, steer, brake, gear/5, vx, vy.
inline constexpr int kRoachMeasurements = 6;

struct EnvConfig {
  std::string net_file;  // path of the town's .net.xml
  TrafficConfig traffic;
  VehicleParams vehicle = DefaultSedan();
  SensorNoise noise;
  MonitorConfig monitors = DefaultTrainingMonitors();
  RewardConfig reward;
  ObservationConfig observation;
  BevSpec bev = DefaultBevSpec();
  double dt = 0.1;            // s per tick
  double start_offset = 2.0;  // m: the ego's rear starts this far into the route
  CameraConfig cameras;       // cameras.enabled = false: no rendering
  WeatherConfig weather;      // preset (and drift) of WorldState::weather
};

struct StepInfo {
  RewardTerms reward;
  EventList events;  // this tick's infractions and endings
  EpisodeEnd end = EpisodeEnd::None;
  double route_completion = 0;  // [0, 1]
  bool affected_by_red_light = false;
};

struct StepResult {
  double reward = 0;
  bool terminated = false;  // the episode ended by its rules
  bool truncated = false;   // ended by the time limit
  StepInfo info;
};

class DrivingEnv {
 public:
  // Creates the TrafficSim from config.traffic.backend unless one is given.
  explicit DrivingEnv(EnvConfig config, std::unique_ptr<TrafficSim> sim = nullptr);
  ~DrivingEnv();

  const Observation& Reset(std::uint64_t seed, const Route& route);
  // The same with the ego's rear `start_offset` m into the route (instead of the config's).
  const Observation& Reset(std::uint64_t seed, const Route& route, double start_offset);
  // ROACH action: acc in [-1, 1] (>= 0 throttle, < 0 brake), steer in [-1, 1] (+ = left).
  StepResult Step(const std::array<double, 2>& action);
  StepResult StepControl(const EgoControl& control);

  const Observation& observation() const { return obs_; }
  const WorldState& world() const { return world_; }
  // SUMO's own clock since Reset, s (equals world().time() when SUMO honours dt).
  double traffic_seconds() const { return sim_->SimSeconds(); }
  const Route& route() const { return route_; }
  const RoadMap& map() const { return town_->map; }
  const std::shared_ptr<const TownModel>& town() const { return town_; }
  const EpisodeMonitor& monitor() const { return *monitor_; }
  const EnvConfig& config() const { return config_; }
  // Weather (preset and drift) from the next Reset on; an unknown preset is a ConfigError there.
  void set_weather(const WeatherConfig& weather) { config_.weather = weather; }
  TrafficSim& traffic() { return *sim_; }
  BevRasterizer& bev() { return *bev_; }
  int observation_channels() const { return obs_.channels; }
  // The camera renderer (nullptr when cameras are disabled).
  const CameraRenderer* cameras() const { return cameras_.get(); }
  // The predictors behind the predicted channel sources (nullptr when every source is gt/off).
  const PerceptionStack* perception() const { return perception_.get(); }
  // Where the predictors' models run (perception/predictor_runner.hpp; null: in this env at
  // batch 1, the default). No effect without a predicted source.
  void UsePredictorRunner(std::shared_ptr<PredictorRunner> runner);

 private:
  void BuildSources();
  std::shared_ptr<PerceptionStack> Perception();
  // The tick's phases, in order.
  StepResult AfterTheEnd() const;
  bool ApplyControl(const EgoControl& control);
  void StepTraffic();
  void AdvanceClock();
  EventList RunMonitors();
  void BuildObservation();
  void ScoreStep(StepResult& result);
  TickContext Context() const;

  EnvConfig config_;
  std::unique_ptr<TrafficSim> sim_;
  std::shared_ptr<const TownModel> town_;  // sim_'s, shared read-only
  std::unique_ptr<EpisodeMonitor> monitor_;
  std::shared_ptr<BevRasterizer> bev_;
  std::vector<std::unique_ptr<ChannelSource>> sources_;
  std::shared_ptr<PerceptionStack> perception_;  // shared by the predicted sources (made on demand)
  std::unique_ptr<CameraRenderer> cameras_;
  std::unique_ptr<DynamicWeather> weather_drift_;  // when config.weather.dynamic
  Route route_;
  WorldState world_;
  Observation obs_;
  std::mt19937_64 sensor_rng_;
  double prev_steer_ = 0;
  bool red_light_measurement_ = false;  // stop_zone: measurement_binary
};

// ROACH's action -> control mapping (SPEC.md "Action").
EgoControl ActionToControl(const std::array<double, 2>& action);

}  // namespace sd
