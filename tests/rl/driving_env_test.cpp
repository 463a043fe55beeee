// DrivingEnv on the real stack (libsumo, town01): the observation, determinism in the seed, the
// autopilot driving it, the action mapping, the measurements and the configured channel
// sources. Each test builds its own env (town01_env.hpp), so none depends on another's episodes.
#include "rl/driving_env.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "rl/autopilot.hpp"
#include "tests/rl/town01_env.hpp"

namespace sd {
namespace {

using test::kTown01Loop;

EnvConfig Config() { return test::Town01Config(); }

std::size_t Hash(const Observation& o) {
  std::size_t h = 1469598103934665603ull;
  for (std::uint8_t b : o.bev) h = (h ^ b) * 1099511628211ull;
  for (float m : o.measurements) h = (h ^ std::hash<float>{}(m)) * 1099511628211ull;
  return h;
}

TEST(DrivingEnv, ObservationLayoutIsRoach) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  const Observation& obs = env.Reset(1, route);
  EXPECT_EQ(obs.channels, 15);
  EXPECT_EQ(obs.bev.size(), 15u * 192 * 192);
  EXPECT_EQ(obs.measurements.size(), 6u);
  // Road under the ego, route drawn ahead of it.
  EXPECT_EQ(obs.bev[0 * 192 * 192 + 140 * 192 + 96], 255);
  EXPECT_EQ(obs.bev[1 * 192 * 192 + 140 * 192 + 96], 255);
  EXPECT_NEAR(obs.gnss.geo.lat, 48.13, 0.05);
  EXPECT_NEAR(obs.gnss.geo.lon, 11.55, 0.05);
}

TEST(DrivingEnv, SameSeedSameEpisodeBitForBit) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  auto run = [&](std::uint64_t seed) {
    Autopilot ap;
    ap.Reset(seed);
    std::size_t h = Hash(env.Reset(seed, route));
    double reward = 0;
    for (int i = 0; i < 300; ++i) {
      const StepResult r = env.Step(ap.Act(env));
      reward += r.reward;
      h = h * 31 + Hash(env.observation());
      if (r.terminated || r.truncated) break;
    }
    return std::make_pair(h, reward);
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(DrivingEnv, AutopilotFollowsTheRouteAndEarnsReward) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  Autopilot ap;
  ap.Reset(2);
  env.Reset(2, route);
  double reward = 0, max_lateral = 0, prev_steer = 0;
  int steps = 0, jerky = 0;
  for (; steps < 600; ++steps) {
    const StepResult r = env.Step(ap.Act(env));
    reward += r.reward;
    jerky += std::abs(env.world().ego.control.steer - prev_steer) > 0.05;
    prev_steer = env.world().ego.control.steer;
    max_lateral = std::max(max_lateral, env.monitor().progress().distance());
    ASSERT_TRUE(std::isfinite(r.reward));
    if (r.terminated || r.truncated) break;
  }
  EXPECT_GT(env.monitor().route_completion(), 0.3);  // 60 s of driving covers a good part
  EXPECT_LT(max_lateral, 1.0);
  EXPECT_LT(jerky, steps / 20) << "steering oscillates";  // smooth: few large steer changes
  EXPECT_GT(reward / steps, 0.3);
}

TEST(DrivingEnv, ActionMappingFollowsRoach) {
  EgoControl c = ActionToControl({0.5, -0.3});
  EXPECT_DOUBLE_EQ(c.throttle, 0.5);
  EXPECT_DOUBLE_EQ(c.brake, 0.0);
  EXPECT_DOUBLE_EQ(c.steer, -0.3);
  c = ActionToControl({-0.7, 2.0});
  EXPECT_DOUBLE_EQ(c.throttle, 0.0);
  EXPECT_DOUBLE_EQ(c.brake, 0.7);
  EXPECT_DOUBLE_EQ(c.steer, 1.0);
}

TEST(DrivingEnv, MeasurementsReportAppliedControlAndVelocity) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  env.Reset(3, route);
  for (int i = 0; i < 30; ++i) env.Step({0.6, 0.0});
  const auto& m = env.observation().measurements;
  EXPECT_FLOAT_EQ(m[0], 0.6f);
  EXPECT_FLOAT_EQ(m[2], 0.0f);
  EXPECT_GT(m[4], 1.0f);  // moving forward
  EXPECT_NEAR(m[4], env.world().ego.vx, 1e-5);
}

// observation.previous_action: false leaves the last control out (zeros), nothing else.
TEST(DrivingEnv, WithoutPreviousActionTheControlMeasurementsAreZero) {
  EnvConfig c = Config();
  c.observation.previous_action = false;
  DrivingEnv env(c);
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  env.Reset(3, route);
  for (int i = 0; i < 30; ++i) env.Step({0.6, 0.3});
  const auto& m = env.observation().measurements;
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 0.f);
  EXPECT_EQ(m[2], 0.f);
  EXPECT_DOUBLE_EQ(env.world().ego.control.throttle, 0.6);  // the control still applies
  EXPECT_GT(m[4], 1.0f);
}

TEST(DrivingEnv, ChannelSourcesComeFromConfig) {
  // `refused` is built while `env` lives, and libsumo allows one simulation per process: libtraci.
  EnvConfig c = Config();
  c.traffic.backend = "libtraci";
  c.observation.sources[ChannelKey::Road] = SourceKind::Off;
  c.observation.sources[ChannelKey::Lane] = SourceKind::Off;
  c.observation.sources[ChannelKey::StopZone] = SourceKind::GtBinary;
  DrivingEnv env(c);
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  const Observation& obs = env.Reset(1, route);
  EXPECT_EQ(obs.channels, 13);
  // stop_zone gt_binary planes are all 0 or all 255.
  const int plane = 192 * 192;
  for (int k = 9; k < 13; ++k) {
    const std::uint8_t first = obs.bev[k * plane];
    for (int i = 0; i < plane; i += 97) ASSERT_EQ(obs.bev[k * plane + i], first);
  }
  EnvConfig bad = Config();
  bad.traffic.backend = "libtraci";
  bad.observation.sources[ChannelKey::Route] = SourceKind::GtBinary;  // stop_zone only
  try {
    DrivingEnv refused(bad);
    ADD_FAILURE() << "route: gt_binary was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("observation.route"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gt, predicted, heatmap, off"), std::string::npos) << e.what();
  }
}

// The BEV history keeps ROACH's moments in seconds at any tick length.
TEST(DrivingEnv, BevHistoryIsInSecondsWhateverTheTick) {
  EnvConfig c = Config();
  c.traffic.backend = "libtraci";
  c.dt = 0.05;
  DrivingEnv half(c);
  EXPECT_EQ(half.config().bev.history, (std::array<int, 4>{-31, -21, -11, -1}));
  c.dt = 0.1;
  DrivingEnv roach(c);
  EXPECT_EQ(roach.config().bev.history, (std::array<int, 4>{-16, -11, -6, -1}));
}

TEST(DrivingEnv, MeasurementBinaryAddsTheRedLightAsASeventhMeasurement) {
  EnvConfig c = Config();
  c.traffic.backend = "libtraci";
  c.observation.sources[ChannelKey::StopZone] = SourceKind::MeasurementBinary;
  DrivingEnv env(c);
  EXPECT_EQ(env.observation_channels(), 11);  // no stop planes
  const Observation& obs = env.Reset(1, BuildRoute(env.map(), kTown01Loop, "r"));
  ASSERT_EQ(obs.measurements.size(), 7u);
  for (int t = 0; t < 30; ++t) {
    const StepResult r = env.Step({0.6, 0.0});
    EXPECT_EQ(obs.measurements[6], r.info.affected_by_red_light ? 1.f : 0.f) << "tick " << t;
    if (r.terminated || r.truncated) break;
  }
}

// With every light off the monitor records no red light and nothing is "affected by a red
// light"; the same drive (no traffic, so the same trajectory) under lit programmes runs reds. The autopilot drives the
// lights-off env; its actions are replayed in the other.
TEST(DrivingEnv, LightsOffMeansNoRedLightIsRecorded) {
  EnvConfig c = Config();
  c.traffic.vehicles = 0;
  c.traffic.pedestrians = 0;
  EnvConfig off = c;
  off.traffic.signal_mode = "off";
  c.traffic.backend = "libtraci";  // libsumo runs one simulation per process
  c.traffic.cycle_scale = 0.3;     // short greens: the drive meets reds
  DrivingEnv dark(off), lit(c);
  const Route route = BuildRoute(dark.map(), kTown01Loop, "r");
  dark.Reset(3, route);
  lit.Reset(3, route);
  Autopilot pilot;
  pilot.Reset(3);
  int red_dark = 0, red_lit = 0, affected_dark = 0, affected_lit = 0;
  bool lit_done = false;
  for (int t = 0; t < 3000; ++t) {
    const auto action = pilot.Act(dark);
    const StepResult d = dark.Step(action);
    for (const Event& e : d.info.events) red_dark += e.type == EventType::RedLight;
    affected_dark += d.info.affected_by_red_light;
    if (!lit_done) {
      const StepResult l = lit.Step(action);
      for (const Event& e : l.info.events) red_lit += e.type == EventType::RedLight;
      affected_lit += l.info.affected_by_red_light;
      lit_done = l.terminated || l.truncated;
    }
    if (d.terminated || d.truncated) break;
  }
  EXPECT_EQ(red_dark, 0);
  EXPECT_EQ(affected_dark, 0);
  EXPECT_GT(red_lit, 0);
  EXPECT_GT(affected_lit, 0);
}

// A non-finite action ends the episode with a numerical-error event instead of crashing.
TEST(DrivingEnv, NonFiniteActionEndsTheEpisodeCleanly) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  env.Reset(1, route);
  const StepResult r = env.Step({std::nan(""), 0.0});
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.info.end, EpisodeEnd::NumericalError);
  ASSERT_EQ(r.info.events.size(), 1u);
  EXPECT_EQ(r.info.events[0].type, EventType::NumericalError);
  EXPECT_TRUE(std::isfinite(env.world().ego.pose.x));
  // Stepping a finished episode does nothing.
  EXPECT_TRUE(env.Step({0.5, 0.0}).terminated);
}

TEST(DrivingEnv, ResetCanStartPartWayAlongTheRoute) {
  DrivingEnv env(Config());
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  env.Reset(2, route, 60.0);
  const Vec2 at = env.world().ego.pose.position();
  // The ego's centre is 60 m + half its length along the route, on the route.
  const double s = 60.0 + 0.5 * env.world().ego.length;
  const Vec2 want = route.waypoints[static_cast<std::size_t>(std::lround(s))].position;
  EXPECT_LT((at - want).norm(), 1.0);
  EXPECT_GT(env.monitor().progress().s, 55.0);
  // SUMO has the ego where we put it, and it drives on from there.
  Autopilot ap;
  ap.Reset(2);
  bool ended_early = false;
  for (int k = 0; k < 50; ++k) {
    const StepResult r = env.Step(ap.Act(env));
    ended_early = ended_early || r.terminated;
  }
  EXPECT_FALSE(ended_early);
  EXPECT_GT(env.monitor().progress().s, 60.0);
}

}  // namespace
}  // namespace sd
