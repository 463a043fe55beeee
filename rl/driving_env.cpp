#include "rl/driving_env.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/config_error.hpp"
#include "core/lane_locator.hpp"
#include "perception/predicted_channel_sources.hpp"
#include "render/bev/gt_channel_source.hpp"
#include "render/camera/camera_renderer.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {

namespace {
// The sources each channel key accepts (SPEC.md "Observation channel sources").
const char* AllowedSources(const std::string& key) {
  if (key == "route") return "gt, predicted, heatmap, off";
  if (key == "stop_zone") return "gt, gt_binary, predicted_binary, off";
  return "gt, predicted, off";
}
bool Allowed(const std::string& key, const std::string& source) {
  const std::string list = std::string(", ") + AllowedSources(key) + ",";
  return list.find(", " + source + ",") != std::string::npos;
}
}  // namespace

EgoControl ActionToControl(const std::array<double, 2>& action) {
  EgoControl c;
  const double acc = std::clamp(action[0], -1.0, 1.0);
  c.throttle = acc >= 0 ? acc : 0.0;
  c.brake = acc < 0 ? -acc : 0.0;
  c.steer = std::clamp(action[1], -1.0, 1.0);
  return c;
}

DrivingEnv::DrivingEnv(EnvConfig config, std::unique_ptr<TrafficSim> sim)
    : config_(std::move(config)), sim_(std::move(sim)) {
  // One definition of the stop-sign zone and of "affected by a red light" for every part.
  config_.bev.stop_zone_length = config_.monitors.stop_zone_length;
  config_.bev.red_light_distance = config_.monitors.light_distance;
  if (!sim_) sim_ = MakeTrafficSim(config_.net_file, config_.traffic);
  monitor_ = std::make_unique<EpisodeMonitor>(sim_->map(), config_.monitors);
  roads_ = std::make_unique<LaneLocator>(sim_->map());
  bev_ = std::make_shared<BevRasterizer>(sim_->map(), config_.bev);
  for (const auto& [key, source] : config_.observation.sources)
    if (std::find(ChannelKeyOrder().begin(), ChannelKeyOrder().end(), key) == ChannelKeyOrder().end())
      throw ConfigError("", "observation." + key, "unknown channel key",
                        "use road, lane, route, vehicles, pedestrians, stop_zone");
  if (config_.cameras.enabled) ValidateCameraConfig(config_.cameras, "");
  // gt / gt_binary: the shared rasterizer; predicted / heatmap / predicted_binary: one shared
  // PerceptionStack, made when the first such source asks, reading this env's sensor readings.
  for (const std::string& key : ChannelKeyOrder()) {
    auto it = config_.observation.sources.find(key);
    const std::string source = it == config_.observation.sources.end() ? "gt" : it->second;
    if (!Allowed(key, source))
      throw ConfigError("", "observation." + key, "unknown source '" + source + "'",
                        std::string("allowed: ") + AllowedSources(key));
    if (source == "off") continue;
    if (!IsPredictedSource(source)) {
      sources_.push_back(MakeGtChannelSource(key, source, bev_));
      continue;
    }
    if (!perception_) {
      PerceptionInputs in;
      in.gnss = &obs_.gnss;
      in.imu = &obs_.imu;
      in.speed = &obs_.speed;
      in.cameras = &obs_.cameras;
      if (config_.cameras.enabled) in.rig = config_.cameras.rig;
      in.map = &sim_->map();
      in.bev = config_.bev;
      in.gt = bev_;
      perception_ = std::make_shared<PerceptionStack>(config_.observation.perception, std::move(in));
    }
    sources_.push_back(MakePredictedChannelSource(key, source, perception_));
  }
  obs_.height = config_.bev.height;
  obs_.width = config_.bev.width;
  obs_.channels = 0;
  for (const auto& s : sources_) obs_.channels += s->num_planes();
  obs_.bev.assign(static_cast<std::size_t>(obs_.channels) * obs_.height * obs_.width, 0);
  world_.dt = config_.dt;
  WeatherPreset(config_.weather.preset);  // ConfigError for an unknown name, now rather than at Reset
  if (config_.cameras.enabled) cameras_ = std::make_unique<CameraRenderer>(sim_->map(), config_.cameras);
}

DrivingEnv::~DrivingEnv() = default;

TickContext DrivingEnv::Context() const {
  TickContext ctx;
  ctx.map = &sim_->map();
  ctx.route = &route_;
  ctx.world = &world_;
  ctx.route_index = monitor_->progress().index;
  ctx.next_stop_sign = monitor_->next_stop_sign();
  return ctx;
}

const Observation& DrivingEnv::Reset(std::uint64_t seed, const Route& route) {
  return Reset(seed, route, config_.start_offset);
}

const Observation& DrivingEnv::Reset(std::uint64_t seed, const Route& route, double start_offset) {
  route_ = route;
  world_ = WorldState{};
  world_.dt = config_.dt;
  world_.weather = WeatherPreset(config_.weather.preset);
  weather_drift_.reset();
  if (config_.weather.dynamic)
    weather_drift_ = std::make_unique<DynamicWeather>(world_.weather, seed, config_.weather.speed);
  EgoState& ego = world_.ego;
  ego.length = config_.vehicle.length;
  ego.width = config_.vehicle.width;
  const double s0 = std::min(route_.length, std::max(0.0, start_offset) + 0.5 * ego.length);
  const Pose2 start = PoseAtArcLength(
      [&] {
        Polyline p;
        p.reserve(route_.waypoints.size());
        for (const auto& w : route_.waypoints) p.push_back(w.position);
        return p;
      }(),
      s0);
  ego.pose = start;
  sensor_rng_.seed(seed ^ 0x5eed5eedULL);
  prev_steer_ = 0;
  sim_->Reset(seed, route_, ego);
  sim_->Read(world_);
  monitor_->Reset(route_, world_);
  for (auto& s : sources_) s->Reset();
  BuildObservation();
  return obs_;
}

StepResult DrivingEnv::Step(const std::array<double, 2>& action) {
  if (!std::isfinite(action[0]) || !std::isfinite(action[1]))
    return StepControl({std::nan(""), std::nan(""), std::nan("")});  // reported as a numerical error
  return StepControl(ActionToControl(action));
}

StepResult DrivingEnv::StepControl(const EgoControl& control) {
  StepResult result;
  if (monitor_->done()) {
    result.terminated = true;
    result.info.end = monitor_->end();
    return result;
  }
  // 1-2: apply control, integrate the ego. A non-finite control or state ends the episode.
  const bool finite = std::isfinite(control.throttle) && std::isfinite(control.steer) && std::isfinite(control.brake);
  if (!finite || !StepVehicle(config_.vehicle, control, config_.dt, world_.ego)) {
    monitor_->ReportNumericalError(world_);
  } else {
    // 3-5: push the ego into SUMO, step SUMO, read actors and signals.
    sim_->SetEgo(world_.ego, monitor_->progress().s);
    sim_->Step();
    sim_->Read(world_);
  }
  ++world_.tick;
  if (weather_drift_) world_.weather = weather_drift_->At(world_.time());
  // 6: monitors.
  result.info.events = monitor_->Update(world_);
  if (monitor_->end() == EpisodeEnd::NumericalError && result.info.events.empty())
    result.info.events.push_back(monitor_->all_events().back());  // reported before Update
  const EventList& events = result.info.events;
  // 7-8: sensors and the observation.
  BuildObservation();
  // 9: reward and termination.
  result.info.reward = RoachReward(config_.reward, world_, *monitor_, events, prev_steer_, roads_.get());
  prev_steer_ = world_.ego.control.steer;
  result.reward = result.info.reward.total();
  result.info.end = monitor_->end();
  result.info.route_completion = monitor_->route_completion();
  result.info.affected_by_red_light = monitor_->affected_by_red_light(world_);
  result.truncated = monitor_->end() == EpisodeEnd::Timeout;
  result.terminated = monitor_->done() && !result.truncated;
  return result;
}

// Sensors first, then the channel sources: predicted sources read this tick's GNSS, IMU,
// speed and camera images (GT sources read the world only, so their planes do not depend on
// this order).
void DrivingEnv::BuildObservation() {
  const EgoState& ego = world_.ego;
  if (sim_->map().geo.valid()) obs_.gnss = ReadGnss(sim_->map().geo, ego, config_.noise, sensor_rng_);
  obs_.imu = ReadImu(ego, config_.noise, sensor_rng_);
  obs_.speed = ReadSpeedometer(ego, config_.noise, sensor_rng_);
  if (cameras_ && world_.tick % config_.cameras.every_ticks == 0) cameras_->Render(world_, obs_.cameras);
  const TickContext ctx = Context();
  std::uint8_t* out = obs_.bev.data();
  const int plane = obs_.height * obs_.width;
  for (auto& s : sources_) s->Observe(ctx);
  for (auto& s : sources_) {
    s->Fill(ctx, out, obs_.height, obs_.width);
    out += static_cast<std::ptrdiff_t>(s->num_planes()) * plane;
  }
  obs_.measurements = {static_cast<float>(ego.control.throttle),
                       static_cast<float>(ego.control.steer),
                       static_cast<float>(ego.control.brake),
                       static_cast<float>(ego.gear / 5.0),
                       static_cast<float>(ego.vx),
                       static_cast<float>(ego.vy)};
}

}  // namespace sd
