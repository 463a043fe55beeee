// PoseLocalizer on a simulated 60 s drive (straight, a 90-degree turn of radius 10 m, a stop and
// a restart) with seeded sensor noise, and the dataset evaluator on a small synthetic dataset
// whose frames follow one consistent trajectory. The evaluation on a real dataset is
// tests/bench/perception_bench.cpp's BM_LocalizationEval.
#include "perception/pose_localizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/config_error.hpp"
#include "dataset/dataset_test_data.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "perception/json_config.hpp"
#include "perception/localization_eval.hpp"

namespace {
using sd::kPi;
using sd::Pose2;
using sd::Vec2;

constexpr double kDt = 0.1;     // s
constexpr double kLever = 1.5;  // m: true side slip vy = kLever * yaw rate (kinematic bicycle)

struct TruthTick {
  Pose2 pose;
  double vx = 0, vy = 0, yaw_rate = 0;  // m/s ego frame, rad/s
  double speed() const { return std::hypot(vx, vy); }
};

// Speed (m/s) and yaw rate (rad/s) of the scripted drive at time t (s).
void Script(double t, double& v, double& w) {
  const double turn_end = 20.0 + (kPi / 2) / 0.5;
  w = 0;
  if (t < 15) {
    v = 8;  // straight, 120 m
  } else if (t < 20) {
    v = 8 - 3 * (t - 15) / 5;  // brake to 5 m/s
  } else if (t < turn_end) {
    v = 5, w = 0.5;  // 90 deg left at R = 10 m
  } else if (t < 30) {
    v = 5;
  } else if (t < 35) {
    v = 35 - t;  // brake to a stop
  } else if (t < 45) {
    v = 0;  // wait 10 s
  } else if (t < 52) {
    v = t - 45;  // restart to 7 m/s
  } else {
    v = 7;
  }
}

// 60 s at 10 Hz, integrated in 20 sub-steps per tick; starts at (100, -50) heading 30 deg.
std::vector<TruthTick> Drive(int ticks = 600) {
  std::vector<TruthTick> out;
  Pose2 p{100, -50, kPi / 6};
  const int sub = 20;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    double v, w;
    Script(t, v, w);
    TruthTick tt;
    tt.pose = p;
    tt.vy = kLever * w;
    tt.vx = std::sqrt(std::max(0.0, v * v - tt.vy * tt.vy));
    tt.yaw_rate = w;
    out.push_back(tt);
    for (int s = 0; s < sub; ++s) {
      const double h = kDt / sub, tm = t + (s + 0.5) * h;
      double vm, wm;
      Script(tm, vm, wm);
      const double vym = kLever * wm, vxm = std::sqrt(std::max(0.0, vm * vm - vym * vym));
      const double yaw_mid = p.yaw + 0.5 * wm * h;
      p.x += (std::cos(yaw_mid) * vxm - std::sin(yaw_mid) * vym) * h;
      p.y += (std::sin(yaw_mid) * vxm + std::cos(yaw_mid) * vym) * h;
      p.yaw += wm * h;
    }
  }
  return out;
}

double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Normal(double std, std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
  return std * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

struct RunStats {
  std::vector<Pose2> estimates;
  double rmse = 0, gnss_rmse = 0, yaw_rmse = 0, us_per_update = 0;
};

// Noise as LocalizerConfig's defaults: GNSS 1 m, gyro 0.01 rad/s, compass 0.05 rad, speed 0.1 m/s.
RunStats RunDrive(sd::PoseLocalizer& loc, const std::vector<TruthTick>& truth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  RunStats st;
  double se = 0, sg = 0, sy = 0, seconds = 0;
  for (const TruthTick& t : truth) {
    const Vec2 gnss = t.pose.position() + Vec2(Normal(1.0, rng), Normal(1.0, rng));
    const double gyro = t.yaw_rate + Normal(0.01, rng);
    const double compass = sd::WrapAngle(t.pose.yaw + Normal(0.05, rng));
    const double speed = std::max(0.0, t.speed() + Normal(0.1, rng));
    const double t0 = ThreadSeconds();
    const Pose2 e = loc.Update(gnss, gyro, compass, speed, kDt);
    seconds += ThreadSeconds() - t0;
    st.estimates.push_back(e);
    se += (e.position() - t.pose.position()).squaredNorm();
    sg += (gnss - t.pose.position()).squaredNorm();
    const double dy = sd::WrapAngle(e.yaw - t.pose.yaw);
    sy += dy * dy;
  }
  const double n = static_cast<double>(truth.size());
  st.rmse = std::sqrt(se / n);
  st.gnss_rmse = std::sqrt(sg / n);
  st.yaw_rmse = std::sqrt(sy / n);
  st.us_per_update = seconds / n * 1e6;
  return st;
}

}  // namespace

TEST(PoseLocalizer, BeatsRawGnssOnASimulatedDrive) {
  const auto truth = Drive();
  ASSERT_NEAR(truth[349].pose.yaw, kPi / 6 + kPi / 2, 0.01);  // the turn happened; stopped by then
  ASSERT_NEAR((truth[440].pose.position() - truth[360].pose.position()).norm(), 0.0, 1e-9);
  sd::PoseLocalizer loc;
  const RunStats st = RunDrive(loc, truth, 7);
  std::printf("simulated drive: RMSE %.3f m (raw GNSS %.3f m), yaw RMSE %.4f rad, %.0f us CPU per update\n", st.rmse,
              st.gnss_rmse, st.yaw_rmse, st.us_per_update);
  EXPECT_GT(st.gnss_rmse, 1.2);  // ~sqrt(2) m
  EXPECT_LT(st.rmse, 0.5);
  EXPECT_LT(st.rmse, 0.35 * st.gnss_rmse);
  EXPECT_LT(st.yaw_rmse, 0.05);
  EXPECT_TRUE(loc.initialised());
  EXPECT_EQ(loc.states(), loc.config().window);
#ifdef NDEBUG
  EXPECT_LT(st.us_per_update, 1000.0);  // the target on one core (measured ~80 us)
#endif
}

TEST(PoseLocalizer, MarginalisationKeepsInformation) {
  // A 2-state window keeps (almost) nothing but the prior: without a proper marginal prior it
  // could not beat GNSS; with one it stays close to the 20-state window.
  const auto truth = Drive();
  sd::LocalizerConfig small;
  small.window = 2;
  sd::PoseLocalizer tiny(small), normal;
  const RunStats a = RunDrive(tiny, truth, 11), b = RunDrive(normal, truth, 11);
  EXPECT_LT(a.rmse, 0.5);
  EXPECT_LT(a.rmse, 1.3 * b.rmse);
}

TEST(PoseLocalizer, SameSeedSameEstimatesBitForBit) {
  const auto truth = Drive(300);
  sd::PoseLocalizer a, b;
  const RunStats ra = RunDrive(a, truth, 3), rb = RunDrive(b, truth, 3);
  ASSERT_EQ(ra.estimates.size(), rb.estimates.size());
  for (std::size_t i = 0; i < ra.estimates.size(); ++i) {
    ASSERT_EQ(ra.estimates[i].x, rb.estimates[i].x) << i;
    ASSERT_EQ(ra.estimates[i].y, rb.estimates[i].y) << i;
    ASSERT_EQ(ra.estimates[i].yaw, rb.estimates[i].yaw) << i;
  }
  sd::PoseLocalizer c;
  const RunStats rc = RunDrive(c, truth, 4);
  EXPECT_NE(ra.estimates.back().x, rc.estimates.back().x);
}

TEST(PoseLocalizer, ResetForgetsEverything) {
  const auto truth = Drive(200);
  sd::PoseLocalizer loc;
  EXPECT_FALSE(loc.initialised());
  const RunStats first = RunDrive(loc, truth, 5);
  loc.Reset();
  EXPECT_FALSE(loc.initialised());
  EXPECT_EQ(loc.states(), 0);
  // After Reset the first update returns its own reading, far from the last estimate.
  const Pose2 p = loc.Update(Vec2(-300, 40), 0, 1.0, 0, kDt);
  EXPECT_EQ(p.x, -300);
  EXPECT_EQ(p.y, 40);
  EXPECT_DOUBLE_EQ(p.yaw, 1.0);
  loc.Reset();
  const RunStats again = RunDrive(loc, truth, 5);
  for (std::size_t i = 0; i < first.estimates.size(); ++i) ASSERT_EQ(first.estimates[i].x, again.estimates[i].x) << i;
}

TEST(PoseLocalizer, WrapsYawAcrossPi) {
  // Driving west (yaw ~ pi) with compass readings on both sides of the cut: no jump in the estimate.
  sd::PoseLocalizer loc;
  std::mt19937_64 rng(9);
  Pose2 e;
  for (int k = 0; k < 100; ++k) {
    const double yaw = kPi + 0.002 * (k - 50);  // crosses pi at k = 50
    e = loc.Update(Vec2(-0.5 * k + Normal(1, rng), Normal(1, rng)), 0.02, sd::WrapAngle(yaw + Normal(0.05, rng)), 5.0,
                   kDt);
    EXPECT_LT(std::abs(sd::WrapAngle(e.yaw - sd::WrapAngle(yaw))), 0.1) << k;
    EXPECT_GT(e.yaw, -kPi);
    EXPECT_LE(e.yaw, kPi);
  }
}

TEST(PoseLocalizer, RejectsBadInput) {
  sd::LocalizerConfig c;
  c.window = 1;
  EXPECT_THROW(sd::PoseLocalizer{c}, sd::ConfigError);
  c = {};
  c.gnss_std = 0;
  EXPECT_THROW(sd::PoseLocalizer{c}, sd::ConfigError);
  c = {};
  c.linear_solver = "magic";
  EXPECT_THROW(sd::PoseLocalizer{c}, sd::ConfigError);
  sd::PoseLocalizer loc;
  EXPECT_THROW(loc.Update(Vec2(NAN, 0), 0, 0, 0, kDt), std::invalid_argument);
  loc.Update(Vec2(0, 0), 0, 0, 0, kDt);
  EXPECT_THROW(loc.Update(Vec2(0, 0), 0, 0, 0, 0.0), std::invalid_argument);
}

TEST(PoseLocalizer, ConfigFromJsonRefusesUnknownKeys) {
  sd::JsonConfig json(nlohmann::json{{"window", 30}, {"gnss_std", 2.0}}, "test.yaml", "localizer");
  sd::LocalizerConfig c;
  c.Read(json);
  json.RejectUnused();
  EXPECT_EQ(c.window, 30);
  EXPECT_EQ(c.gnss_std, 2.0);
  sd::JsonConfig bad(nlohmann::json{{"windw", 30}}, "test.yaml", "localizer");
  c.Read(bad);
  EXPECT_THROW(bad.RejectUnused(), sd::ConfigError);
}

namespace {

// Two episodes whose frames follow Drive(): true pose and velocity consistent, GNSS lat/lon an
// affine image of the position (noise-free, as the collected datasets), other fields random.
void WriteTrajectoryDataset(const sd_test::fs::path& dir, int frames) {
  const auto truth = Drive(frames);
  std::mt19937_64 rng(1);
  sd::DatasetIndex index;
  index.config_name = "test";
  index.config_hash = sd::TextHash("x");
  index.seed = 5;
  index.target_frames = 2LL * frames;
  index.towns = {"town01"};
  index.complete = true;
  auto to_latlon = [](double x, double y) -> std::array<double, 2> {
    return {44.0 + y / 111000.0, 11.0 + x / 80000.0};
  };
  for (int e = 0; e < 2; ++e) {
    sd::EpisodeMeta m = sd_test::SmallMeta(e, "validation");
    m.target_xy = {{100, -50}, {200, -50}, {150, 50}, {90, 20}};
    m.target_latlon.clear();
    for (const auto& t : m.target_xy) m.target_latlon.push_back(to_latlon(t[0], t[1]));
    sd::EpisodeWriterOptions opt;
    opt.small_chunk = 16;
    sd::EpisodeWriter w((dir / sd::EpisodeFileName(e)).string(), m, opt);
    for (int i = 0; i < frames; ++i) {
      sd::DatasetFrame f = sd_test::RandomFrame(rng, i);
      const TruthTick& t = truth[i];
      f.pose = {t.pose.x, t.pose.y, sd::WrapAngle(t.pose.yaw)};
      f.velocity = {t.vx, t.vy, t.yaw_rate};
      const auto ll = to_latlon(t.pose.x, t.pose.y);
      f.gnss = {ll[0], ll[1], 0};
      f.imu[3] = t.yaw_rate;
      f.imu[4] = sd::WrapAngle(t.pose.yaw);
      f.speed = t.speed();
      w.Append(f);
    }
    m.end = "completed";
    w.Finish(m);
    sd_test::AddToIndex(index, e, m, frames);
  }
  index.Save((dir / "index.json").string());
}

}  // namespace

TEST(LocalizationEval, SimulatedAndRecordedSensorsOnASyntheticDataset) {
  const auto dir = sd_test::FreshDir("localization");
  WriteTrajectoryDataset(dir, 200);
  sd::DatasetReader reader(dir.string(), "validation", true);
  ASSERT_EQ(reader.episodes(), 2) << (reader.skipped().empty() ? "" : reader.skipped()[0]);

  sd::LocalizationEvalConfig cfg;
  const sd::LocalizationResult sim = sd::EvaluateLocalization(reader, cfg);
  EXPECT_EQ(sim.frames, 400);
  EXPECT_EQ(sim.episodes, 2);
  EXPECT_TRUE(std::isfinite(sim.rmse_m));
  EXPECT_GT(sim.gnss_rmse_m, 1.0);
  EXPECT_LT(sim.rmse_m, 0.6 * sim.gnss_rmse_m);
  EXPECT_LT(sim.yaw_rmse_rad, 0.05);
  EXPECT_GE(sim.max_error_m, sim.mean_error_m);
  const nlohmann::json j = sim.ToJson();
  for (const char* key :
       {"model", "rmse_m", "gnss_rmse_m", "gnss_std_m", "yaw_rmse_rad", "max_error_m", "frames", "episodes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["model"], "localization");
  EXPECT_EQ(j["gnss_std_m"], 1.0);
  EXPECT_EQ(j["frames"], 400);
  EXPECT_NE(sim.Table().find("RMSE"), std::string::npos);
  // The two episodes drive the same trajectory but draw different noise.
  cfg.seed = 1;
  const sd::LocalizationResult other = sd::EvaluateLocalization(reader, cfg);
  EXPECT_NE(other.rmse_m, sim.rmse_m);
  EXPECT_EQ(sd::EvaluateLocalization(reader, cfg).rmse_m, other.rmse_m);

  // Recorded sensors are noise-free here: the fit maps lat/lon back to the truth.
  cfg.use_recorded_sensors = true;
  const sd::LocalizationResult rec = sd::EvaluateLocalization(reader, cfg);
  EXPECT_EQ(rec.ToJson()["mode"], "recorded");
  EXPECT_LT(rec.fit_residual_m, 0.01);
  EXPECT_LT(rec.gnss_rmse_m, 0.01);
  EXPECT_LT(rec.rmse_m, 0.05);
}

TEST(LocalizationEval, LatLonFitRefusesCollinearTargets) {
  sd::EpisodeMeta m = sd_test::SmallMeta(0);
  m.target_xy = {{0, 0}, {10, 0}};
  m.target_latlon = {{44.0, 11.0}, {44.0, 11.0001}};
  EXPECT_THROW(sd::FitLatLonToMap(m, "ep.h5"), sd::DatasetError);
  m.target_xy = {{0, 0}, {10, 0}, {20, 0}};
  m.target_latlon = {{44.0, 11.0}, {44.0, 11.0001}, {44.0, 11.0002}};
  EXPECT_THROW(sd::FitLatLonToMap(m, "ep.h5"), sd::DatasetError);
  m.target_xy = {{0, 0}, {10, 0}, {0, 10}};
  m.target_latlon = {{44.0, 11.0}, {44.0, 11.000125}, {44.00009, 11.0}};
  const sd::LatLonToMap fit = sd::FitLatLonToMap(m, "ep.h5");
  const Vec2 p = fit(44.00009, 11.000125);
  EXPECT_NEAR(p.x(), 10, 1e-6);
  EXPECT_NEAR(p.y(), 10, 1e-6);
}
