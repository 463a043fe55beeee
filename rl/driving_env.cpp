#include "rl/driving_env.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/channel_key.hpp"
#include "core/config_error.hpp"
#include "perception/predicted_channel_sources.hpp"
#include "render/bev/gt_channel_source.hpp"
#include "render/camera/camera_renderer.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {

namespace {

// ROACH's history offsets are frames at 10 Hz; at another tick length each plane keeps its
// moment in seconds (-16: 1.5 s back, -16 ticks at 0.1 s, -31 at 0.05 s).
std::array<int, bev::kHistory> HistoryAtTick(std::array<int, bev::kHistory> history, double dt) {
  for (int& offset : history) offset = -(static_cast<int>(std::lround((-offset - 1) * 0.1 / dt)) + 1);
  return history;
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
  config_.bev.history = HistoryAtTick(config_.bev.history, config_.dt);
  config_.traffic.dt = config_.dt;  // SUMO steps as long as the ego's tick
  if (!sim_) sim_ = MakeTrafficSim(config_.net_file, config_.traffic);
  town_ = sim_->town();  // read and indexed once per net in this process
  monitor_ = std::make_unique<EpisodeMonitor>(town_, config_.monitors);
  bev_ = std::make_shared<BevRasterizer>(town_->map, config_.bev);
  if (config_.cameras.enabled) ValidateCameraConfig(config_.cameras, "");
  BuildSources();
  obs_.height = config_.bev.height;
  obs_.width = config_.bev.width;
  obs_.channels = 0;
  for (const auto& s : sources_) obs_.channels += s->num_planes();
  obs_.bev.assign(static_cast<std::size_t>(obs_.channels) * obs_.height * obs_.width, 0);
  obs_.measurements.assign(kRoachMeasurements + (red_light_measurement_ ? 1 : 0), 0.f);
  world_.dt = config_.dt;
  WeatherPreset(config_.weather.preset);  // ConfigError for an unknown name, now rather than at Reset
  if (config_.cameras.enabled) cameras_ = std::make_unique<CameraRenderer>(sim_->map(), config_.cameras);
}

// gt / gt_binary: the shared rasterizer; predicted / heatmap / predicted_binary: one shared
// PerceptionStack; measurement_binary: a measurement, no planes; off: nothing.
void DrivingEnv::BuildSources() {
  for (ChannelKey key : AllChannelKeys()) {
    const SourceKind source = config_.observation.source(key);
    if (!SourceAllowed(key, source))
      throw ConfigError("", std::string("observation.") + ChannelKeyName(key),
                        std::string("unknown source '") + SourceKindName(source) + "'",
                        "allowed: " + AllowedSourceNames(key));
    if (source == SourceKind::Off) continue;
    if (source == SourceKind::MeasurementBinary) {
      red_light_measurement_ = true;
      continue;
    }
    if (IsPredicted(source))
      sources_.push_back(MakePredictedChannelSource(key, source, Perception()));
    else
      sources_.push_back(MakeGtChannelSource(key, source, bev_));
  }
}

// The predictors, made when the first predicted source asks, reading this env's sensors.
std::shared_ptr<PerceptionStack> DrivingEnv::Perception() {
  if (perception_) return perception_;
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
  return perception_;
}

DrivingEnv::~DrivingEnv() = default;

void DrivingEnv::UsePredictorRunner(std::shared_ptr<PredictorRunner> runner) {
  if (perception_) perception_->SetRunner(std::move(runner));
}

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

// One tick, as the header lists its phases.
StepResult DrivingEnv::StepControl(const EgoControl& control) {
  if (monitor_->done()) return AfterTheEnd();
  if (ApplyControl(control)) StepTraffic();  // 1-2, then 3-5
  AdvanceClock();
  StepResult result;
  result.info.events = RunMonitors();  // 6
  BuildObservation();                  // 7-8
  ScoreStep(result);                   // 9
  return result;
}

// A step after the episode ended changes nothing and says so.
StepResult DrivingEnv::AfterTheEnd() const {
  StepResult result;
  result.terminated = true;
  result.info.end = monitor_->end();
  return result;
}

// 1-2: apply the control and integrate the ego; a non-finite control or state is reported as a
// numerical error (the episode ends) and the traffic is not stepped.
bool DrivingEnv::ApplyControl(const EgoControl& control) {
  const bool finite = std::isfinite(control.throttle) && std::isfinite(control.steer) && std::isfinite(control.brake);
  if (finite && StepVehicle(config_.vehicle, control, config_.dt, world_.ego)) return true;
  monitor_->ReportNumericalError(world_);
  return false;
}

// 3-5: push the ego into SUMO, step SUMO, read actors and signals.
void DrivingEnv::StepTraffic() {
  sim_->SetEgo(world_.ego, monitor_->progress().s);
  sim_->Step();
  sim_->Read(world_);
}

// The integer tick count advances; the weather drifts with the time derived from it.
void DrivingEnv::AdvanceClock() {
  ++world_.tick;
  if (weather_drift_) world_.weather = weather_drift_->At(world_.time());
}

// 6: the monitors' events of this tick (with a numerical error reported before them).
EventList DrivingEnv::RunMonitors() {
  EventList events = monitor_->Update(world_);
  if (monitor_->end() == EpisodeEnd::NumericalError && events.empty()) events.push_back(monitor_->all_events().back());
  return events;
}

// 9: reward, the step's info and the terminations.
void DrivingEnv::ScoreStep(StepResult& result) {
  result.info.reward = RoachReward(config_.reward, world_, *monitor_, result.info.events, prev_steer_, &town_->lanes);
  prev_steer_ = world_.ego.control.steer;
  result.reward = result.info.reward.total();
  result.info.end = monitor_->end();
  result.info.route_completion = monitor_->route_completion();
  result.info.affected_by_red_light = monitor_->affected_by_red_light(world_);
  result.truncated = monitor_->end() == EpisodeEnd::Timeout;
  result.terminated = monitor_->done() && !result.truncated;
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
  float* m = obs_.measurements.data();
  const bool prev = config_.observation.previous_action;
  m[0] = prev ? static_cast<float>(ego.control.throttle) : 0.f;
  m[1] = prev ? static_cast<float>(ego.control.steer) : 0.f;
  m[2] = prev ? static_cast<float>(ego.control.brake) : 0.f;
  m[3] = static_cast<float>(ego.gear / 5.0);
  m[4] = static_cast<float>(ego.vx);
  m[5] = static_cast<float>(ego.vy);
  if (red_light_measurement_) m[kRoachMeasurements] = monitor_->affected_by_red_light(world_) ? 1.f : 0.f;
}

}  // namespace sd
