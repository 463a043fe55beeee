// PoseLocalizer: the ego pose (x, y in m of a local metric frame, yaw in rad CCW from +x) from
// noisy GNSS positions (already in that frame), the gyroscope's yaw rate, the compass and the
// speedometer, as a sliding-window least-squares problem solved by Ceres at every tick; the
// oldest state leaving the window is marginalised into a Gaussian prior on the next one.
// Route targets go into the ego frame of the estimate with ToFrame (core/geometry.hpp).
#pragma once

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include "core/geometry.hpp"

namespace sd {

class JsonConfig;

// Defaults: the sensor stds of the evaluator's simulated sensors (LocalizationEvalConfig), a 2 s
// window; lever_arm, slip_std and yaw_process_std chosen on the hour dataset's validation split
// (simulated sensors: RMSE 0.23 m; lever_arm 0 gives 0.48 m, slip_std 0.01 / 0.05 give 0.23 / 0.26 m).
struct LocalizerConfig {
  int window = 20;                 // ticks (states) in the sliding window, >= 2
  double gnss_std = 1.0;           // m, GNSS position noise per axis
  double gyro_std = 0.01;          // rad/s, gyroscope (yaw rate) noise
  double compass_std = 0.05;       // rad, compass noise
  double speed_std = 0.1;          // m/s, speedometer noise
  double slip_std = 0.02;          // m per tick: unmodelled motion (slip, discretisation), along and across
  double yaw_process_std = 0.001;  // rad per tick: unmodelled yaw change
  // m: the tracked point lies this far ahead of the axle that does not slip, so it moves sideways
  // at lever_arm * yaw rate (kinematic side slip; 1.5 m for the default sedan's box centre, whose
  // rear axle is 1.5 m behind it). 0 moves it along its heading only.
  double lever_arm = 1.5;
  int max_iterations = 10;  // Ceres iterations per update (warm-started: usually 1-3 are used)
  // Ceres linear solver: sparse_normal_cholesky (default; 77 us per update at window 20, against
  // 194 us for dense_normal_cholesky and 1.1 ms for dense_qr) | dense_normal_cholesky | dense_qr.
  std::string linear_solver = "sparse_normal_cholesky";

  // Throws ConfigError (naming `source` and the key) on a value out of range.
  void Validate(const std::string& source = "LocalizerConfig") const;
  // Reads the keys above (same names) from a JSON object, unknown keys left to the caller's
  // RejectUnused; then validates.
  void Read(JsonConfig& json);
};

class PoseLocalizer {
 public:
  explicit PoseLocalizer(LocalizerConfig config = {});  // validates config (ConfigError)
  ~PoseLocalizer();
  PoseLocalizer(PoseLocalizer&&) noexcept;
  PoseLocalizer& operator=(PoseLocalizer&&) noexcept;
  PoseLocalizer(const PoseLocalizer&) = delete;
  PoseLocalizer& operator=(const PoseLocalizer&) = delete;

  // Forgets every state and the prior; the next Update starts from its own GNSS and compass.
  void Reset();
  // One tick: GNSS position (m, the local frame), gyro yaw rate (rad/s), compass (rad CCW from
  // +x), speed (m/s, >= 0) and dt (s since the previous tick; ignored on the first). The motion
  // from the previous tick to this one uses the mean of the two ticks' speed and yaw rate.
  // Returns the estimate of this tick (yaw wrapped to (-pi, pi]). Throws std::invalid_argument
  // on a non-finite reading or dt <= 0.
  Pose2 Update(const Vec2& gnss_xy, double gyro_z, double compass, double speed, double dt);
  bool initialised() const { return !ticks_.empty(); }

  const LocalizerConfig& config() const { return config_; }
  int states() const { return static_cast<int>(ticks_.size()); }  // ticks now in the window
  int last_iterations() const { return last_iterations_; }        // Ceres iterations of the last Update
  std::int64_t updates() const { return updates_; }               // Updates since construction or Reset

 private:
  struct Tick {
    double state[3] = {0, 0, 0};  // x, y (m), yaw (rad, unwrapped: continuous along the window)
    double gyro = 0, speed = 0, dt = 0;
    std::unique_ptr<ceres::CostFunction> gnss, compass;  // factors on this state
    std::unique_ptr<ceres::CostFunction> motion;         // from the previous tick to this one (null on the first)
  };
  // Gaussian prior on the first state of the window: |S (x - mean) + offset|^2, yaw difference wrapped.
  struct Prior {
    bool active = false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Zero();  // upper triangular
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::unique_ptr<ceres::CostFunction> factor;
  };

  void MarginaliseOldest();
  void Solve();

  LocalizerConfig config_;
  std::deque<Tick> ticks_;
  Prior prior_;
  int last_iterations_ = 0;
  std::int64_t updates_ = 0;
};

}  // namespace sd
