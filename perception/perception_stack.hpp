// PerceptionStack: the learned predictors behind one env's "predicted" channel sources
// (perception/predicted_channel_sources.hpp), shared by them as the GT sources share one
// BevRasterizer. It owns the models some source needs (BEV segmentation, route generator, stop
// classifier), a PoseLocalizer fed by the env's GNSS/IMU/speedometer, and the per-tick results,
// computed once per world tick on the first Observe. It never reads privileged state (the true
// ego pose, actors, signals, the route index): only the sensors, the route's GNSS targets
// (the leaderboard's global plan, map frame) and the map's geo reference. Poses: map frame (m,
// rad); BEV planes: BevSpec geometry, uint8, 255 = present.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/channel_source.hpp"
#include "core/geometry.hpp"
#include "core/sensors.hpp"
#include "perception/bev_history.hpp"
#include "perception/bev_warp.hpp"  // WarpBevPlane, with which the stack warps its planes
#include "perception/pose_localizer.hpp"
#include "perception/predictor_runner.hpp"
#include "perception/target_heatmap.hpp"
#include "perception/target_tracker.hpp"
#include "render/bev/bev_rasterizer.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/camera/camera_images.hpp"
#include "render/camera/camera_rig.hpp"

namespace sd {

// The `observation:` keys of the predicted sources (experiments/configs/README.md).
struct PerceptionConfig {
  // observation.models.{bev,route,stop}: checkpoints (perception_checkpoint.hpp). Relative
  // paths resolve against the working directory here; the experiment config makes them absolute.
  std::string bev_model = "experiments/models/bev_static.pt";
  std::string route_model = "experiments/models/route.pt";
  std::string stop_model = "experiments/models/stop.pt";
  double heatmap_sigma_m = kDefaultTargetHeatmapSigma;  // observation.heatmap_sigma_m, m
  LocalizerConfig localization;                         // observation.localization
  std::string device = "cpu";                           // observation.device: cpu | cuda | cuda:N
  // m: the next target is passed (tracking moves on) once it lies behind the estimated ego
  // (x < 0 in its frame) or within this distance.
  double target_reached_m = 3.0;
};

// What the stack reads from its env. The pointers are the env's latest readings (its
// Observation's fields) and must outlive the stack; the env writes them before the sources'
// Observe in every tick.
struct PerceptionInputs {
  const GnssReading* gnss = nullptr;
  const ImuReading* imu = nullptr;
  const double* speed = nullptr;          // m/s, speedometer
  const CameraImages* cameras = nullptr;  // images of `rig` (their tick says when rendered)
  std::optional<CameraRig> rig;           // the env's camera rig; empty when cameras are disabled
  const RoadMap* map = nullptr;           // geo: GNSS lat/lon -> map frame
  BevSpec bev = DefaultBevSpec();         // the observation's geometry
  // GT planes for the route model's road/lane input when neither road nor lane is predicted.
  std::shared_ptr<BevRasterizer> gt;
};

struct PerceptionModels;  // the torch side (perception_models.hpp)

class PerceptionStack {
 public:
  // Throws ConfigError on a bad device or a map without a projection (no GNSS); loads nothing.
  PerceptionStack(PerceptionConfig config, PerceptionInputs inputs);
  ~PerceptionStack();
  PerceptionStack(const PerceptionStack&) = delete;
  PerceptionStack& operator=(const PerceptionStack&) = delete;

  // Called by the sources' factory: loads (once) and checks what channel `key` needs; errors
  // are ConfigError naming observation.<key> (no cameras, a missing checkpoint, another rig or
  // BEV geometry, a class the BEV model lacks). UseBevClass returns the class's index in the
  // model's output; cls: road | lane | vehicle | pedestrian.
  int UseBevClass(const std::string& cls, const std::string& key);
  void UseRouteModel(const std::string& key);
  void UseHeatmap(const std::string& key);
  void UseStopModel(const std::string& key);

  // Where the models run (perception/predictor_runner.hpp): `runner`, or with null the
  // stack's own models at batch 1 (the default). The stack keeps its state either way.
  void SetRunner(std::shared_ptr<PredictorRunner> runner);
  // What the loaded models need of a runner: BEV planes per prediction (0: no BEV model), and
  // whether the route and stop models are used.
  int bev_classes() const;
  bool uses_route() const;
  bool uses_stop() const;

  // Episode start: forgets the history, the localiser's window and the target index.
  void Reset();
  // Once per world tick (further calls of the same tick are ignored; a lower tick starts a new
  // episode): localiser update, BEV prediction and stop probability when the cameras rendered
  // this tick (else the last ones are kept), history, next-target tracking.
  void Observe(const TickContext& ctx);

  const BevSpec& spec() const { return in_.bev; }
  // The current tick's plane of BEV class `cls` (an index from UseBevClass), predicted from
  // the last camera frame and warped into the current estimated ego frame.
  void FillBevPlane(int cls, std::uint8_t* plane);
  // The 4 history planes (BevSpec::history, oldest first) of dynamic class `cls`, each the
  // prediction of that time warped into the current estimated ego frame (nearest), clamped to
  // the oldest tick at episode start.
  void FillBevHistory(int cls, std::uint8_t* planes);
  // Route generator output for this tick (computed once per tick; see the .cpp for its input).
  void FillRoute(const TickContext& ctx, std::uint8_t* plane);
  // Gaussian heatmap of the next target (zeros when the route has no targets).
  void FillHeatmap(std::uint8_t* plane);
  // Whether the stop model said "affected by a red light" at history slot k (0 oldest, 3 now).
  bool StopAffected(int slot) const;

  // Estimates of the current tick.
  const Pose2& pose() const { return pose_; }          // map frame
  int next_target() const { return tracker_.next(); }  // index into Route::targets (-1: none)
  const std::array<float, 10>& targets_ego() const { return tracker_.targets_ego(); }  // 5 x (x fwd, y left), m
  float stop_probability() const { return stop_p_; }
  // Whether the route model's road/lane input comes from the BEV model (see FillRoute).
  bool route_input_predicted() const;

 private:
  const BevHistory::Snapshot* SlotSnapshot(int slot) const;
  void RunCameraModels();
  void RequireCameras(const std::string& key, const char* what) const;

  PerceptionConfig config_;
  PerceptionInputs in_;
  std::unique_ptr<PerceptionModels> models_;
  std::shared_ptr<PredictorRunner> local_, runner_;  // runner_: local_ unless SetRunner gave another
  PoseLocalizer localizer_;
  std::vector<int> dyn_classes_;       // BEV class indices kept in the history
  bool bev_road_lane_used_ = false;    // some road or lane channel is predicted
  int road_cls_ = -1, lane_cls_ = -1;  // their classes in the BEV model (-1 none)

  // Per tick.
  bool observed_ = false;
  std::int64_t tick_ = -1;
  Pose2 pose_;
  std::int64_t bev_camera_tick_ = -1, stop_camera_tick_ = -1;  // camera frames already used
  std::vector<std::uint8_t> bev_;                              // classes x plane, last prediction (zeros before one)
  Pose2 bev_pose_;                                             // estimated pose of that prediction
  float stop_p_ = 0;
  bool stop_affected_ = false;
  const Route* route_ = nullptr;
  TargetTracker tracker_;  // the plan's next targets (reached: config_.target_reached_m)
  std::vector<std::uint8_t> route_plane_;
  std::int64_t route_tick_ = -1;
  BevHistory history_;  // one snapshot per tick (planes of dyn_classes_, in that order)
};

}  // namespace sd
