#include "perception/perception_stack.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/config_error.hpp"
#include "perception/perception_models.hpp"

namespace sd {
namespace {

// The stack's own models, at batch 1 in this process.
class LocalRunner final : public PredictorRunner {
 public:
  explicit LocalRunner(PerceptionModels& m) : m_(m) {}

  void RunCameraModels(const CameraImages& cams, std::uint8_t* bev_planes, float* stop_p) override {
    if (bev_planes) {
      std::vector<const std::uint8_t*> images;
      for (int k = 0; k < cams.count; ++k) images.push_back(cams.rgb_of(k));
      m_.bev->Predict(images, bev_planes, m_.device);
    }
    if (stop_p) *stop_p = m_.stop->Probability(cams.rgb_of(m_.stop_camera), cams.width, cams.height, m_.device);
  }

  void RunRoute(const std::uint8_t* road, const std::uint8_t* lane, const float* targets,
                std::uint8_t* route) override {
    m_.route->Predict(road, lane, targets, route, m_.device);
  }

 private:
  PerceptionModels& m_;
};

}  // namespace

PerceptionStack::PerceptionStack(PerceptionConfig config, PerceptionInputs inputs)
    : config_(std::move(config)),
      in_(std::move(inputs)),
      models_(std::make_unique<PerceptionModels>()),
      local_(std::make_shared<LocalRunner>(*models_)),
      runner_(local_),
      tracker_(config_.target_reached_m) {
  if (!in_.gnss || !in_.imu || !in_.speed || !in_.cameras || !in_.map)
    throw std::invalid_argument("PerceptionStack: the sensor inputs and the map must not be null");
  models_->device = PerceptionDevice(config_.device);
  if (!(config_.heatmap_sigma_m > 0))
    throw ConfigError("", "observation.heatmap_sigma_m", "expected a positive std (m)", "e.g. 2.0");
  config_.localization.Validate("observation.localization");
  localizer_ = PoseLocalizer(config_.localization);
  if (!in_.map->geo.valid())
    throw ConfigError("", "observation", "predicted channels localise from GNSS, but the map has no projection",
                      "use a network with a <location projParameter=...> (the bundled towns have one)");
  history_.Resize(static_cast<std::size_t>(in_.bev.history_depth()));
}

PerceptionStack::~PerceptionStack() = default;

void PerceptionStack::SetRunner(std::shared_ptr<PredictorRunner> runner) {
  runner_ = runner ? std::move(runner) : local_;
}

int PerceptionStack::bev_classes() const { return models_->bev ? static_cast<int>(models_->bev->classes().size()) : 0; }
bool PerceptionStack::uses_route() const { return models_->route != nullptr; }
bool PerceptionStack::uses_stop() const { return models_->stop != nullptr; }

void PerceptionStack::RequireCameras(const std::string& key, const char* what) const {
  if (!in_.rig)
    throw ConfigError("", "observation." + key, std::string(what) + " needs the cameras", "set cameras.enabled: true");
}

int PerceptionStack::UseBevClass(const std::string& cls, const std::string& key) {
  RequireCameras(key, "predicted");
  PerceptionModels& m = *models_;
  if (!m.bev) {
    m.LoadBev(config_.bev_model, *in_.rig, in_.bev, key);
    bev_.assign(m.bev->classes().size() * static_cast<std::size_t>(in_.bev.plane_size()), 0);
    const auto& classes = m.bev->classes();
    for (std::size_t k = 0; k < classes.size(); ++k) {
      if (classes[k] == "road") road_cls_ = static_cast<int>(k);
      if (classes[k] == "lane") lane_cls_ = static_cast<int>(k);
    }
  }
  const int index = m.BevClass(cls, config_.bev_model, key);
  if (cls == "road" || cls == "lane") bev_road_lane_used_ = true;
  if (cls == "vehicle" || cls == "pedestrian") {
    if (std::find(dyn_classes_.begin(), dyn_classes_.end(), index) == dyn_classes_.end()) dyn_classes_.push_back(index);
  }
  return index;
}

void PerceptionStack::UseRouteModel(const std::string& key) {
  PerceptionModels& m = *models_;
  if (m.route) return;
  m.LoadRoute(config_.route_model, in_.bev, key);
  if (!in_.gt) throw std::invalid_argument("PerceptionStack: the route model needs the GT rasterizer as a fallback");
}

void PerceptionStack::UseHeatmap(const std::string&) {}

void PerceptionStack::UseStopModel(const std::string& key) {
  RequireCameras(key, "predicted_binary");
  PerceptionModels& m = *models_;
  if (m.stop) return;
  m.LoadStop(config_.stop_model, *in_.rig, key);
}

void PerceptionStack::Reset() {
  observed_ = false;
  tick_ = -1;
  localizer_.Reset();
  pose_ = Pose2{};
  bev_camera_tick_ = stop_camera_tick_ = -1;
  std::fill(bev_.begin(), bev_.end(), 0);
  bev_pose_ = Pose2{};
  stop_p_ = 0;
  stop_affected_ = false;
  tracker_.Reset();
  route_tick_ = -1;
  history_.Clear();
}

void PerceptionStack::Observe(const TickContext& ctx) {
  if (!ctx.world) throw std::invalid_argument("PerceptionStack::Observe: ctx.world is null");
  const std::int64_t tick = ctx.world->tick;
  if (observed_ && tick == tick_) return;
  if (observed_ && tick < tick_) Reset();  // a new episode without Reset
  const double dt = observed_ ? static_cast<double>(tick - tick_) * ctx.world->dt : ctx.world->dt;
  observed_ = true;
  tick_ = tick;

  // 1 localise: GNSS lat/lon -> map frame, with gyro, compass and speed.
  const Vec2 gnss_xy = in_.map->geo.FromGeo(in_.gnss->geo);
  pose_ = localizer_.Update(gnss_xy, in_.imu->gyro_z, in_.imu->compass, *in_.speed, dt);

  // 2 the camera models, on the frames not used yet (the last results stand in between).
  RunCameraModels();

  // 3 history: one snapshot per tick.
  history_.Push(tick, bev_pose_, stop_affected_, bev_.data(), dyn_classes_,
                static_cast<std::size_t>(in_.bev.plane_size()));

  // 4 the next targets of the plan, in the estimated ego frame.
  tracker_.Update(ctx.route, pose_);
}

// The BEV and stop models on the camera frame when it is new to them (one runner call for both).
void PerceptionStack::RunCameraModels() {
  const CameraImages& cams = *in_.cameras;
  PerceptionModels& m = *models_;
  const bool bev_due = m.bev && cams.tick >= 0 && cams.tick != bev_camera_tick_;
  const bool stop_due = m.stop && cams.tick >= 0 && cams.tick != stop_camera_tick_;
  if (!bev_due && !stop_due) return;
  if (bev_due) {
    const auto& rig = m.bev->config().rig.cameras;
    if (cams.count != static_cast<int>(rig.size()) || cams.width != rig[0].width || cams.height != rig[0].height)
      throw std::logic_error("PerceptionStack: the camera images do not match the BEV model's rig");
  }
  float p = stop_p_;
  runner_->RunCameraModels(cams, bev_due ? bev_.data() : nullptr, stop_due ? &p : nullptr);
  if (bev_due) {
    bev_camera_tick_ = cams.tick;
    bev_pose_ = pose_;
  }
  if (stop_due) {
    stop_p_ = p;
    stop_affected_ = m.stop->Affected(p);
    stop_camera_tick_ = cams.tick;
  }
}

const BevHistory::Snapshot* PerceptionStack::SlotSnapshot(int slot) const {
  if (history_.empty()) return nullptr;
  return history_.Back(-in_.bev.history[static_cast<std::size_t>(slot)] - 1);
}

void PerceptionStack::FillBevPlane(int cls, std::uint8_t* plane) {
  const std::size_t P = static_cast<std::size_t>(in_.bev.plane_size());
  if (cls < 0 || static_cast<std::size_t>(cls + 1) * P > bev_.size())
    throw std::invalid_argument("PerceptionStack::FillBevPlane: no BEV class " + std::to_string(cls));
  WarpBevPlane(in_.bev, bev_.data() + static_cast<std::size_t>(cls) * P, bev_pose_, pose_, plane);
}

void PerceptionStack::FillBevHistory(int cls, std::uint8_t* planes) {
  const auto it = std::find(dyn_classes_.begin(), dyn_classes_.end(), cls);
  if (it == dyn_classes_.end())
    throw std::invalid_argument("PerceptionStack::FillBevHistory: class " + std::to_string(cls) + " has no history");
  const std::size_t P = static_cast<std::size_t>(in_.bev.plane_size());
  const std::size_t k = static_cast<std::size_t>(it - dyn_classes_.begin());
  for (int slot = 0; slot < bev::kHistory; ++slot) {
    std::uint8_t* out = planes + static_cast<std::size_t>(slot) * P;
    const BevHistory::Snapshot* s = SlotSnapshot(slot);
    if (!s) {
      std::memset(out, 0, P);
      continue;
    }
    WarpBevPlane(in_.bev, s->dyn.data() + k * P, s->pose, pose_, out);
  }
}

// The route model's road/lane input: the BEV model's planes when road or lane is a predicted
// channel (the agent then drives on predicted static channels, and the route is generated
// from the same masks), else the GT rasterizer's road and lane planes (road/lane gt or off:
// the privileged static map, as the channels the agent sees). The targets always come from
// the localiser and the plan.
void PerceptionStack::FillRoute(const TickContext& ctx, std::uint8_t* plane) {
  PerceptionModels& m = *models_;
  if (!m.route) throw std::logic_error("PerceptionStack::FillRoute: UseRouteModel was not called");
  const std::size_t P = static_cast<std::size_t>(in_.bev.plane_size());
  const float* targets = tracker_.targets_ego().data();
  if (route_tick_ != tick_ || route_plane_.size() != P) {
    route_plane_.resize(P);
    if (route_input_predicted()) {
      std::vector<std::uint8_t> road_lane(2 * P);
      FillBevPlane(road_cls_, road_lane.data());
      FillBevPlane(lane_cls_, road_lane.data() + P);
      runner_->RunRoute(road_lane.data(), road_lane.data() + P, targets, route_plane_.data());
    } else {
      const std::uint8_t* gt = in_.gt->Planes(ctx);
      runner_->RunRoute(gt + bev::kRoad * P, gt + bev::kLane * P, targets, route_plane_.data());
    }
    route_tick_ = tick_;
  }
  std::memcpy(plane, route_plane_.data(), P);
}

bool PerceptionStack::route_input_predicted() const {
  return models_->bev && bev_road_lane_used_ && road_cls_ >= 0 && lane_cls_ >= 0;
}

void PerceptionStack::FillHeatmap(std::uint8_t* plane) {
  if (tracker_.next() < 0) {
    std::memset(plane, 0, static_cast<std::size_t>(in_.bev.plane_size()));
    return;
  }
  const auto& targets = tracker_.targets_ego();
  RenderTargetHeatmap(in_.bev, targets[0], targets[1], config_.heatmap_sigma_m, plane);
}

bool PerceptionStack::StopAffected(int slot) const {
  const BevHistory::Snapshot* s = SlotSnapshot(slot);
  return s && s->stop;
}

}  // namespace sd
