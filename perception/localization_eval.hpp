// LocalizationEval: PoseLocalizer run over each episode of a driving dataset in frame order,
// its position and yaw compared with the true pose (DatasetFrame::pose, map frame). Every frame
// is counted, the first ticks of an episode (window not yet full, estimate close to raw GNSS)
// included. eval-perception --model localization prints its ToJson().
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "perception/dataset/dataset_reader.hpp"
#include "perception/pose_localizer.hpp"

namespace sd {

class JsonConfig;

struct LocalizationEvalConfig {
  // Window, process noise and solver of the localiser. In simulated mode its four sensor stds
  // are replaced by the simulated ones below (the localiser is told the true noise levels); in
  // recorded mode they are used as given (set them to the collection's `sensors:` section).
  LocalizerConfig localizer;
  // false (default): simulate the sensors from the true trajectory, independent Gaussian noise
  // per reading as core/sensors.cpp draws it (the collected datasets have noise-free sensors:
  // no `sensors:` section in experiments/configs/collect.yaml). true: use the recorded GNSS
  // (lat/lon mapped to the map frame by an affine fit to the episode's route targets, which are
  // stored both ways), gyro, compass and speedometer.
  bool use_recorded_sensors = false;
  // Simulated noise, our choice (a consumer GNSS receiver and MEMS IMU): per axis / per reading.
  double gnss_std = 1.0;      // m
  double gyro_std = 0.01;     // rad/s
  double compass_std = 0.05;  // rad
  double speed_std = 0.1;     // m/s (the reading is clamped at 0, as the speedometer's)
  // Episode e (EpisodeMeta::episode) draws from std::mt19937_64(EpisodeSeed(seed, e)).
  std::uint64_t seed = 0;

  // Reads `localizer` (an object with LocalizerConfig's keys), use_recorded_sensors, the four
  // stds and seed; throws ConfigError on a bad value (unknown keys left to RejectUnused).
  void Read(JsonConfig& json);
  void Validate(const std::string& source = "LocalizationEvalConfig") const;
};

std::uint64_t EpisodeSeed(std::uint64_t base, int episode);

struct LocalizationResult {
  std::string mode;           // simulated | recorded
  double rmse_m = 0;          // position RMSE of the estimate over all frames, m
  double gnss_rmse_m = 0;     // position RMSE of the raw GNSS readings (map frame), m
  double gnss_std_m = 0;      // GNSS std simulated (simulated) or assumed by the localiser (recorded), m
  double yaw_rmse_rad = 0;    // RMSE of the wrapped yaw error, rad
  double mean_error_m = 0;    // mean position error, m
  double max_error_m = 0;     // largest position error, m
  double fit_residual_m = 0;  // recorded mode: largest residual of the lat/lon -> xy fits over the targets, m
  std::int64_t frames = 0;
  int episodes = 0;
  double update_us = 0;  // mean CPU time (this thread) of one PoseLocalizer::Update, microseconds (not in ToJson)

  // {"model":"localization","mode":..,"rmse_m":..,"gnss_rmse_m":..,"gnss_std_m":..,
  //  "yaw_rmse_rad":..,"mean_error_m":..,"max_error_m":..,"frames":..,"episodes":..}
  nlohmann::json ToJson() const;
  // A plain-text table of the same numbers plus the cost per update.
  std::string Table() const;
};

// Runs the localiser over every episode of `reader` (one fresh PoseLocalizer state per episode,
// dt from EpisodeMeta::dt). Throws ConfigError on a bad config and DatasetError when an
// episode's frames are unreadable, or (recorded mode) when its route targets cannot fix the
// lat/lon -> xy map (fewer than 3 non-collinear pairs, or a fit residual above 1 m).
LocalizationResult EvaluateLocalization(const DatasetReader& reader, const LocalizationEvalConfig& config);

// The affine map (x, y) = A (lat - lat0, lon - lon0) + c fitted to an episode's route targets.
struct LatLonToMap {
  double lat0 = 0, lon0 = 0;          // deg, the targets' mean
  double a[2][2] = {{0, 0}, {0, 0}};  // m/deg
  double c[2] = {0, 0};               // m
  double max_residual_m = 0;          // over the fitted pairs
  Vec2 operator()(double lat, double lon) const;
};
// Throws DatasetError naming `file` when fewer than 3 non-collinear pairs are given.
LatLonToMap FitLatLonToMap(const EpisodeMeta& meta, const std::string& file);

}  // namespace sd
