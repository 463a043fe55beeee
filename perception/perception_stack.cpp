#include "perception/perception_stack.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/config_error.hpp"
#include "perception/bev_segmentation.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/route_generator.hpp"
#include "perception/stop_classifier.hpp"

namespace sd {
namespace {

constexpr int kTargets = 5;  // targets fed to the route model (Batch::target_ego)

std::string ObsKey(const std::string& key) { return "observation." + key; }

bool SameGeometry(const BevSpec& a, const BevSpec& b) {
  return a.width == b.width && a.height == b.height && a.pixels_per_meter == b.pixels_per_meter &&
         a.ego_col == b.ego_col && a.ego_row() == b.ego_row();
}

std::string Geometry(const BevSpec& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + " px at " + std::to_string(s.pixels_per_meter) +
         " px/m";
}

}  // namespace

void WarpBevPlane(const BevSpec& spec, const std::uint8_t* src, const Pose2& from, const Pose2& to, std::uint8_t* dst) {
  const std::size_t P = static_cast<std::size_t>(spec.plane_size());
  if (from.x == to.x && from.y == to.y && from.yaw == to.yaw) {
    std::memcpy(dst, src, P);
    return;
  }
  // Destination pixel -> map frame -> source pixel: affine, from three points.
  const BevFrame dst_frame(spec, to), src_frame(spec, from);
  const cv::Point2f q0 = src_frame.ToPixel(dst_frame.ToWorld({0.f, 0.f}));
  const cv::Point2f q1 = src_frame.ToPixel(dst_frame.ToWorld({1.f, 0.f}));
  const cv::Point2f q2 = src_frame.ToPixel(dst_frame.ToWorld({0.f, 1.f}));
  const cv::Matx23d m(q1.x - q0.x, q2.x - q0.x, q0.x, q1.y - q0.y, q2.y - q0.y, q0.y);
  const cv::Mat in(spec.height, spec.width, CV_8UC1, const_cast<std::uint8_t*>(src));
  cv::Mat out(spec.height, spec.width, CV_8UC1, dst);
  cv::warpAffine(in, out, m, out.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
}

struct PerceptionStack::Models {
  torch::Device device{torch::kCPU};
  std::unique_ptr<PerceptionTask> bev_owner, route_owner, stop_owner;
  BevSegmentationTask* bev = nullptr;
  RouteTask* route = nullptr;
  StopTask* stop = nullptr;
  int stop_camera = -1;  // index of the stop model's camera in the env's rig
};

PerceptionStack::PerceptionStack(PerceptionConfig config, PerceptionInputs inputs)
    : config_(std::move(config)), in_(std::move(inputs)), models_(std::make_unique<Models>()) {
  if (!in_.gnss || !in_.imu || !in_.speed || !in_.cameras || !in_.map)
    throw std::invalid_argument("PerceptionStack: the sensor inputs and the map must not be null");
  try {
    models_->device = torch::Device(config_.device);
  } catch (const std::exception&) {
    throw ConfigError("", "observation.device", "unknown device '" + config_.device + "'", "use cpu or cuda");
  }
  if (models_->device.is_cuda() && !torch::cuda::is_available())
    throw ConfigError("", "observation.device", "CUDA is not available in this build or on this machine", "use cpu");
  if (!(config_.heatmap_sigma_m > 0))
    throw ConfigError("", "observation.heatmap_sigma_m", "expected a positive std (m)", "e.g. 2.0");
  config_.localization.Validate("observation.localization");
  localizer_ = PoseLocalizer(config_.localization);
  if (!in_.map->geo.valid())
    throw ConfigError("", "observation", "predicted channels localise from GNSS, but the map has no projection",
                      "use a network with a <location projParameter=...> (the bundled towns have one)");
  ring_.resize(static_cast<std::size_t>(in_.bev.history_depth()));
}

PerceptionStack::~PerceptionStack() = default;

void PerceptionStack::RequireCameras(const std::string& key, const char* what) const {
  if (!in_.rig)
    throw ConfigError("", ObsKey(key), std::string(what) + " needs the cameras", "set cameras.enabled: true");
}

namespace {
// Loads a checkpoint for observation.<key>, naming the config key on failure.
std::unique_ptr<PerceptionTask> LoadFor(const std::string& path, const char* type, const std::string& key,
                                        torch::Device device) {
  const std::string models_key = std::string("observation.models.") + type;
  if (!std::filesystem::exists(path))
    throw ConfigError("", ObsKey(key), "the " + std::string(type) + " model '" + path + "' does not exist",
                      "train one (sumodrive train-perception) or set " + models_key);
  try {
    return LoadPerceptionModel(path, type, device);
  } catch (const ConfigError& e) {
    throw ConfigError("", ObsKey(key), std::string("cannot use ") + models_key + ": " + e.what());
  }
}
}  // namespace

int PerceptionStack::UseBevClass(const std::string& cls, const std::string& key) {
  RequireCameras(key, "predicted");
  Models& m = *models_;
  if (!m.bev) {
    m.bev_owner = LoadFor(config_.bev_model, "bev", key, m.device);
    m.bev = dynamic_cast<BevSegmentationTask*>(m.bev_owner.get());
    if (!m.bev) throw ConfigError(config_.bev_model, "model_type", "not a BEV segmentation model");
    try {
      m.bev->CheckRig(*in_.rig, "the env's cameras (cameras.rig)");
    } catch (const ConfigError& e) {
      throw ConfigError("", ObsKey(key), "cannot use " + config_.bev_model + ": " + e.problem(), e.hint());
    }
    const BevSpec& ms = m.bev->config().bev;
    if (!SameGeometry(ms, in_.bev))
      throw ConfigError("", ObsKey(key),
                        "the BEV model " + config_.bev_model + " predicts " + Geometry(ms) + ", the observation is " +
                            Geometry(in_.bev),
                        "use the model's BEV size (bev.size, bev.pixels_per_meter) or retrain");
    bev_.assign(m.bev->classes().size() * static_cast<std::size_t>(in_.bev.plane_size()), 0);
    const auto& classes = m.bev->classes();
    for (std::size_t k = 0; k < classes.size(); ++k) {
      if (classes[k] == "road") road_cls_ = static_cast<int>(k);
      if (classes[k] == "lane") lane_cls_ = static_cast<int>(k);
    }
  }
  const auto& classes = m.bev->classes();
  const auto it = std::find(classes.begin(), classes.end(), cls);
  if (it == classes.end()) {
    std::string have;
    for (const auto& c : classes) have += (have.empty() ? "" : ", ") + c;
    throw ConfigError("", ObsKey(key),
                      "the BEV model " + config_.bev_model + " predicts [" + have + "], not '" + cls + "'",
                      "use a four-class BEV model (observation.models.bev) or another source for " + key);
  }
  const int index = static_cast<int>(it - classes.begin());
  if (cls == "road" || cls == "lane") bev_road_lane_used_ = true;
  if (cls == "vehicle" || cls == "pedestrian") {
    if (std::find(dyn_classes_.begin(), dyn_classes_.end(), index) == dyn_classes_.end()) dyn_classes_.push_back(index);
  }
  return index;
}

void PerceptionStack::UseRouteModel(const std::string& key) {
  Models& m = *models_;
  if (m.route) return;
  if (!SameGeometry(in_.bev, DefaultBevSpec()))
    throw ConfigError("", ObsKey(key),
                      "the route model works on the " + Geometry(DefaultBevSpec()) + " BEV, not " + Geometry(in_.bev),
                      "leave bev.size and bev.pixels_per_meter at their defaults");
  m.route_owner = LoadFor(config_.route_model, "route", key, m.device);
  m.route = dynamic_cast<RouteTask*>(m.route_owner.get());
  if (!m.route) throw ConfigError(config_.route_model, "model_type", "not a route model");
  if (!in_.gt) throw std::invalid_argument("PerceptionStack: the route model needs the GT rasterizer as a fallback");
}

void PerceptionStack::UseHeatmap(const std::string&) {}

void PerceptionStack::UseStopModel(const std::string& key) {
  RequireCameras(key, "predicted_binary");
  Models& m = *models_;
  if (m.stop) return;
  m.stop_owner = LoadFor(config_.stop_model, "stop", key, m.device);
  m.stop = dynamic_cast<StopTask*>(m.stop_owner.get());
  if (!m.stop) throw ConfigError(config_.stop_model, "model_type", "not a stop model");
  const std::string& name = m.stop->config().camera;
  const auto& cams = in_.rig->cameras;
  for (std::size_t k = 0; k < cams.size(); ++k)
    if (cams[k].name == name) m.stop_camera = static_cast<int>(k);
  if (m.stop_camera < 0)
    throw ConfigError("", ObsKey(key), "the stop model looks through camera '" + name + "', the rig has none",
                      "add a camera named '" + name + "' to cameras.rig");
  const nlohmann::json cam = m.stop->ModelMeta().value("camera", nlohmann::json::object());
  const int w = cam.value("width", 0), h = cam.value("height", 0);
  const CameraSpec& c = cams[static_cast<std::size_t>(m.stop_camera)];
  if (w > 0 && h > 0 && (w != c.width || h != c.height))
    throw ConfigError("", ObsKey(key),
                      "the stop model was trained on " + std::to_string(w) + "x" + std::to_string(h) + " images of '" +
                          name + "', the rig's are " + std::to_string(c.width) + "x" + std::to_string(c.height),
                      "use the rig the model was trained with");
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
  next_ = -1;
  targets_ego_.fill(0.f);
  route_tick_ = -1;
  head_ = -1;
  count_ = 0;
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
  const CameraImages& cams = *in_.cameras;
  Models& m = *models_;
  if (m.bev && cams.tick >= 0 && cams.tick != bev_camera_tick_) {
    PredictBev();
    bev_camera_tick_ = cams.tick;
    bev_pose_ = pose_;
  }
  if (m.stop && cams.tick >= 0 && cams.tick != stop_camera_tick_) {
    stop_p_ = m.stop->Probability(cams.rgb_of(m.stop_camera), cams.width, cams.height, m.device);
    stop_affected_ = m.stop->Affected(stop_p_);
    stop_camera_tick_ = cams.tick;
  }

  // 3 history: one snapshot per tick.
  const int cap = static_cast<int>(ring_.size());
  head_ = (head_ + 1) % cap;
  count_ = std::min(count_ + 1, cap);
  Snapshot& s = ring_[static_cast<std::size_t>(head_)];
  s.tick = tick;
  s.pose = bev_pose_;
  s.stop = stop_affected_;
  const std::size_t P = static_cast<std::size_t>(in_.bev.plane_size());
  s.dyn.resize(dyn_classes_.size() * P);
  for (std::size_t k = 0; k < dyn_classes_.size(); ++k)
    std::memcpy(s.dyn.data() + k * P, bev_.data() + static_cast<std::size_t>(dyn_classes_[k]) * P, P);

  // 4 the next targets of the plan, in the estimated ego frame.
  TrackTargets(ctx.route);
}

void PerceptionStack::PredictBev() {
  const CameraImages& cams = *in_.cameras;
  BevSegmentationTask& bev = *models_->bev;
  const auto& rig = bev.config().rig.cameras;
  if (cams.count != static_cast<int>(rig.size()) || cams.width != rig[0].width || cams.height != rig[0].height)
    throw std::logic_error("PerceptionStack: the camera images do not match the BEV model's rig");
  std::vector<const std::uint8_t*> images;
  for (int k = 0; k < cams.count; ++k) images.push_back(cams.rgb_of(k));
  bev.Predict(images, bev_.data(), models_->device);
}

// Tracking: the index only moves forward; it advances past every target that lies behind the
// estimated ego (x < 0 in its frame) or within target_reached_m of it, stopping at the last.
// (The dataset's labels move on once the ego's arc length passes the target's, i.e. about
// when x turns negative; the 3 m radius switches a little earlier, before the target slides
// under the car.) The 5 targets from it on are padded with the last.
void PerceptionStack::TrackTargets(const Route* route) {
  targets_ego_.fill(0.f);
  if (!route || route->targets.empty()) {
    next_ = -1;
    return;
  }
  const int n = static_cast<int>(route->targets.size());
  next_ = std::clamp(next_, 0, n - 1);
  const double r2 = config_.target_reached_m * config_.target_reached_m;
  while (next_ < n - 1) {
    const Vec2 t = ToFrame(pose_, route->targets[static_cast<std::size_t>(next_)].position);
    if (t.x() >= 0 && t.squaredNorm() > r2) break;
    ++next_;
  }
  for (int k = 0; k < kTargets; ++k) {
    const int i = std::min(next_ + k, n - 1);
    const Vec2 t = ToFrame(pose_, route->targets[static_cast<std::size_t>(i)].position);
    targets_ego_[2 * k] = static_cast<float>(t.x());
    targets_ego_[2 * k + 1] = static_cast<float>(t.y());
  }
}

const PerceptionStack::Snapshot* PerceptionStack::SlotSnapshot(int slot) const {
  if (count_ == 0) return nullptr;
  const int cap = static_cast<int>(ring_.size());
  const int back = std::min(std::max(0, -in_.bev.history[static_cast<std::size_t>(slot)] - 1), count_ - 1);
  return &ring_[static_cast<std::size_t>((head_ - back + cap) % cap)];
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
    const Snapshot* s = SlotSnapshot(slot);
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
  Models& m = *models_;
  if (!m.route) throw std::logic_error("PerceptionStack::FillRoute: UseRouteModel was not called");
  const std::size_t P = static_cast<std::size_t>(in_.bev.plane_size());
  if (route_tick_ != tick_ || route_plane_.size() != P) {
    route_plane_.resize(P);
    if (route_input_predicted()) {
      std::vector<std::uint8_t> road_lane(2 * P);
      FillBevPlane(road_cls_, road_lane.data());
      FillBevPlane(lane_cls_, road_lane.data() + P);
      m.route->Predict(road_lane.data(), road_lane.data() + P, targets_ego_.data(), route_plane_.data(), m.device);
    } else {
      const std::uint8_t* gt = in_.gt->Planes(ctx);
      m.route->Predict(gt + bev::kRoad * P, gt + bev::kLane * P, targets_ego_.data(), route_plane_.data(), m.device);
    }
    route_tick_ = tick_;
  }
  std::memcpy(plane, route_plane_.data(), P);
}

bool PerceptionStack::route_input_predicted() const {
  return models_->bev && bev_road_lane_used_ && road_cls_ >= 0 && lane_cls_ >= 0;
}

void PerceptionStack::FillHeatmap(std::uint8_t* plane) {
  if (next_ < 0) {
    std::memset(plane, 0, static_cast<std::size_t>(in_.bev.plane_size()));
    return;
  }
  RenderTargetHeatmap(in_.bev, targets_ego_[0], targets_ego_[1], config_.heatmap_sigma_m, plane);
}

bool PerceptionStack::StopAffected(int slot) const {
  const Snapshot* s = SlotSnapshot(slot);
  return s && s->stop;
}

}  // namespace sd
