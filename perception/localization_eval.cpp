// LocalizationEval: per episode, sensor readings (simulated from the truth, or recorded) fed to
// a PoseLocalizer tick by tick; errors of the estimate and of the raw GNSS accumulated over
// all frames.
#include "perception/localization_eval.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <sstream>

#include "core/config_error.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/json_config.hpp"

namespace sd {

namespace {

// N(0, std^2) by Box-Muller, as core/sensors.cpp draws it (the same on every standard library);
// draws nothing when std <= 0.
double Gaussian(double std, std::mt19937_64& rng) {
  if (!(std > 0)) return 0.0;
  auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  const double u1 = uniform(), u2 = uniform();
  return std * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

struct Reading {
  Vec2 gnss{0, 0};
  double gyro = 0, compass = 0, speed = 0;
};

Reading Simulate(const DatasetFrame& f, const LocalizationEvalConfig& c, std::mt19937_64& rng) {
  Reading r;
  const double dx = Gaussian(c.gnss_std, rng), dy = Gaussian(c.gnss_std, rng);
  r.gnss = Vec2(f.pose[0] + dx, f.pose[1] + dy);
  r.gyro = f.velocity[2] + Gaussian(c.gyro_std, rng);
  r.compass = WrapAngle(f.pose[2] + Gaussian(c.compass_std, rng));
  r.speed = std::max(0.0, std::hypot(f.velocity[0], f.velocity[1]) + Gaussian(c.speed_std, rng));
  return r;
}

// CPU time of the calling thread, s (the cost per update on one core, whatever else runs).
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::uint64_t EpisodeSeed(std::uint64_t base, int episode) {
  // splitmix64 of (base, episode): nearby bases and episodes give unrelated streams.
  std::uint64_t z = base + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(episode) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void LocalizationEvalConfig::Validate(const std::string& source) const {
  localizer.Validate(source + ": localizer");
  auto positive = [&](double v, const char* key, const char* hint) {
    if (!(v > 0) || !std::isfinite(v))
      throw ConfigError(source, key, "must be a positive number, got " + std::to_string(v), hint);
  };
  positive(gnss_std, "gnss_std", "simulated GNSS noise per axis in m, e.g. 1.0");
  positive(gyro_std, "gyro_std", "simulated gyroscope noise in rad/s, e.g. 0.01");
  positive(compass_std, "compass_std", "simulated compass noise in rad, e.g. 0.05");
  positive(speed_std, "speed_std", "simulated speedometer noise in m/s, e.g. 0.1");
}

void LocalizationEvalConfig::Read(JsonConfig& json) {
  JsonConfig sub(json.Object("localizer"), json.source(), json.Path("localizer"));
  localizer.Read(sub);
  sub.RejectUnused();
  json.Read("use_recorded_sensors", use_recorded_sensors);
  json.Read("gnss_std", gnss_std);
  json.Read("gyro_std", gyro_std);
  json.Read("compass_std", compass_std);
  json.Read("speed_std", speed_std);
  int seed_value = static_cast<int>(seed);
  json.Read("seed", seed_value);
  if (seed_value < 0) throw ConfigError(json.source(), json.Path("seed"), "must be >= 0", "e.g. 0");
  seed = static_cast<std::uint64_t>(seed_value);
  Validate(json.source());
}

Vec2 LatLonToMap::operator()(double lat, double lon) const {
  const double u = lat - lat0, v = lon - lon0;
  return {a[0][0] * u + a[0][1] * v + c[0], a[1][0] * u + a[1][1] * v + c[1]};
}

LatLonToMap FitLatLonToMap(const EpisodeMeta& meta, const std::string& file) {
  const std::size_t n = std::min(meta.target_xy.size(), meta.target_latlon.size());
  const std::string hint =
      "recorded GNSS needs the episode's route targets (target_xy and target_latlon, at least 3 not on "
      "one line) to map lat/lon to the map frame; evaluate in simulated mode instead";
  if (n < 3) throw DatasetError(file, "only " + std::to_string(n) + " route target pair(s); " + hint);
  LatLonToMap m;
  for (std::size_t i = 0; i < n; ++i) {
    m.lat0 += meta.target_latlon[i][0] / static_cast<double>(n);
    m.lon0 += meta.target_latlon[i][1] / static_cast<double>(n);
  }
  Eigen::MatrixXd design(n, 3);
  Eigen::MatrixXd xy(n, 2);
  for (std::size_t i = 0; i < n; ++i) {
    design(i, 0) = meta.target_latlon[i][0] - m.lat0;
    design(i, 1) = meta.target_latlon[i][1] - m.lon0;
    design(i, 2) = 1.0;
    xy(i, 0) = meta.target_xy[i][0];
    xy(i, 1) = meta.target_xy[i][1];
  }
  // Spread of the targets across their principal line, in metres (1 deg lat ~ 111 km).
  const double m_per_deg = 111320.0;
  Eigen::MatrixXd centred(n, 2);
  centred.col(0) = design.col(0) * m_per_deg;
  centred.col(1) = design.col(1) * m_per_deg * std::cos(DegToRad(m.lat0));
  const Eigen::JacobiSVD<Eigen::MatrixXd> spread(centred);
  const double across = spread.singularValues()(1) / std::sqrt(static_cast<double>(n));
  if (!(across > 1.0))
    throw DatasetError(file, "the " + std::to_string(n) + " route targets lie on one line (spread across it " +
                                 Fixed(across, 3) + " m); " + hint);
  const Eigen::MatrixXd coef = design.colPivHouseholderQr().solve(xy);  // 3 x 2
  for (int k = 0; k < 2; ++k) {
    m.a[k][0] = coef(0, k);
    m.a[k][1] = coef(1, k);
    m.c[k] = coef(2, k);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = m(meta.target_latlon[i][0], meta.target_latlon[i][1]);
    m.max_residual_m = std::max(m.max_residual_m, (p - Vec2(meta.target_xy[i][0], meta.target_xy[i][1])).norm());
  }
  if (!(m.max_residual_m <= 1.0))
    throw DatasetError(file, "the affine lat/lon -> xy fit to the route targets is off by " +
                                 Fixed(m.max_residual_m, 2) + " m (more than 1 m); " + hint);
  return m;
}

LocalizationResult EvaluateLocalization(const DatasetReader& reader, const LocalizationEvalConfig& config) {
  config.Validate();
  LocalizerConfig lc = config.localizer;
  if (!config.use_recorded_sensors) {
    lc.gnss_std = config.gnss_std;
    lc.gyro_std = config.gyro_std;
    lc.compass_std = config.compass_std;
    lc.speed_std = config.speed_std;
  }
  PoseLocalizer localizer(lc);
  LocalizationResult res;
  res.mode = config.use_recorded_sensors ? "recorded" : "simulated";
  res.gnss_std_m = config.use_recorded_sensors ? lc.gnss_std : config.gnss_std;

  double sum_sq = 0, sum_gnss_sq = 0, sum_yaw_sq = 0, sum_err = 0, update_seconds = 0;
  DatasetFrame f;
  std::int64_t global = 0;
  for (int slot = 0; slot < reader.episodes(); ++slot) {
    const EpisodeReader& episode = reader.episode(slot);
    const EpisodeMeta& meta = episode.meta();
    std::mt19937_64 rng(EpisodeSeed(config.seed, meta.episode));
    LatLonToMap fit;
    if (config.use_recorded_sensors) {
      fit = FitLatLonToMap(meta, episode.path());
      res.fit_residual_m = std::max(res.fit_residual_m, fit.max_residual_m);
    }
    localizer.Reset();
    std::int64_t prev_tick = 0;
    for (std::int64_t i = 0; i < episode.frames(); ++i, ++global) {
      reader.Read(global, f, /*with_bev=*/false, /*with_cameras=*/false);
      Reading r;
      if (config.use_recorded_sensors) {
        r.gnss = fit(f.gnss[0], f.gnss[1]);
        r.gyro = f.imu[3];
        r.compass = f.imu[4];
        r.speed = f.speed;
      } else {
        r = Simulate(f, config, rng);
      }
      const double dt = i == 0 ? meta.dt : static_cast<double>(std::max<std::int64_t>(1, f.tick - prev_tick)) * meta.dt;
      prev_tick = f.tick;
      const double t0 = ThreadSeconds();
      const Pose2 est = localizer.Update(r.gnss, r.gyro, r.compass, r.speed, dt);
      update_seconds += ThreadSeconds() - t0;

      const Vec2 truth(f.pose[0], f.pose[1]);
      const double err = (est.position() - truth).norm();
      const double yaw_err = WrapAngle(est.yaw - f.pose[2]);
      sum_sq += err * err;
      sum_err += err;
      sum_gnss_sq += (r.gnss - truth).squaredNorm();
      sum_yaw_sq += yaw_err * yaw_err;
      res.max_error_m = std::max(res.max_error_m, err);
      ++res.frames;
    }
    ++res.episodes;
  }
  if (res.frames > 0) {
    const double n = static_cast<double>(res.frames);
    res.rmse_m = std::sqrt(sum_sq / n);
    res.gnss_rmse_m = std::sqrt(sum_gnss_sq / n);
    res.yaw_rmse_rad = std::sqrt(sum_yaw_sq / n);
    res.mean_error_m = sum_err / n;
    res.update_us = update_seconds / n * 1e6;
  }
  return res;
}

nlohmann::json LocalizationResult::ToJson() const {
  return {{"model", "localization"},
          {"mode", mode},
          {"rmse_m", rmse_m},
          {"gnss_rmse_m", gnss_rmse_m},
          {"gnss_std_m", gnss_std_m},
          {"yaw_rmse_rad", yaw_rmse_rad},
          {"mean_error_m", mean_error_m},
          {"max_error_m", max_error_m},
          {"frames", frames},
          {"episodes", episodes}};
}

std::string LocalizationResult::Table() const {
  std::ostringstream o;
  o << "localization (" << mode << " sensors), " << frames << " frames, " << episodes << " episodes\n";
  o << "  position RMSE      " << Fixed(rmse_m, 3) << " m   (raw GNSS " << Fixed(gnss_rmse_m, 3) << " m, std "
    << Fixed(gnss_std_m, 2) << " m)\n";
  o << "  mean / max error   " << Fixed(mean_error_m, 3) << " / " << Fixed(max_error_m, 3) << " m\n";
  o << "  yaw RMSE           " << Fixed(yaw_rmse_rad, 4) << " rad\n";
  if (mode == "recorded") o << "  lat/lon fit        " << Fixed(fit_residual_m, 3) << " m max residual\n";
  o << "  cost per update    " << Fixed(update_us, 1) << " us\n";
  return o.str();
}

}  // namespace sd
