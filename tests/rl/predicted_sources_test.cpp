// Predicted channel sources (perception/predicted_channel_sources.hpp) inside a DrivingEnv on
// town01: each fills its channel with the right planes and values, the heatmap peaks at the
// next target, the vehicle history is the past predictions warped into the current estimated
// frame, and what the stack cannot serve is refused by key. Tiny untrained checkpoints are
// written by the test (the shipped models may not exist); the env is predicted_sources_env.hpp's
// (libtraci). The per-tick cost of each source is measured by tests/bench/env_bench.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "perception/bev_segmentation.hpp"
#include "perception/camera_rig_json.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/predicted_channel_sources.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"
#include "sumo_bridge/net_reader.hpp"
#include "tests/rl/predicted_sources_env.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::kTown01Loop;
using test::kTown01Net;
constexpr int kPlane = 192 * 192;

struct Checkpoints {
  std::string bev_static, bev_four, bev_other_rig, bev_coarse, route, stop;
};

// Where this process writes its checkpoints; removed when the tests end.
fs::path ScratchDir() { return fs::temp_directory_path() / ("sd_predicted_sources_" + std::to_string(::getpid())); }
class RemoveScratch : public ::testing::Environment {
  void TearDown() override { fs::remove_all(ScratchDir()); }
};
[[maybe_unused]] const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

// Untrained models, small enough to run every tick in a test.
const Checkpoints& TinyCheckpoints() {
  static const Checkpoints c = [] {
    const fs::path dir = ScratchDir();
    fs::create_directories(dir);
    torch::manual_seed(0);
    const json bev = {{"input_width", 128},
                      {"input_height", 64},
                      {"encoder_channels", {8, 8, 16, 16}},
                      {"decoder_channels", {8, 16, 16}},
                      {"coarse_channels", 8},
                      {"fine_channels", 8}};
    Checkpoints k;
    json b = bev;
    b["classes"] = {"road", "lane"};
    k.bev_static = test::SaveUntrainedCheckpoint(dir, "bev_static.pt", "bev", b);
    json coarse = b;  // the policy's 96 px at 2.5 px/m
    coarse["bev_size"] = 96;
    coarse["bev_pixels_per_meter"] = 2.5;
    coarse["grid_rows"] = coarse["grid_cols"] = 24;
    k.bev_coarse = test::SaveUntrainedCheckpoint(dir, "bev_coarse.pt", "bev", coarse);
    b["classes"] = {"road", "lane", "vehicle", "pedestrian"};
    k.bev_four = test::SaveUntrainedCheckpoint(dir, "bev_four.pt", "bev", b);
    CameraRig rig = DefaultCameraRig();
    rig.cameras[1].yaw = 45.0 * kPi / 180.0;
    b["cameras"] = CameraRigToJson(rig);
    k.bev_other_rig = test::SaveUntrainedCheckpoint(dir, "bev_other_rig.pt", "bev", b);
    k.route = test::SaveUntrainedCheckpoint(dir, "route.pt", "route",
                                            {{"d_model", 16}, {"heads", 2}, {"channels", {8, 8, 16}}});
    k.stop = test::SaveUntrainedCheckpoint(
        dir, "stop.pt", "stop",
        {{"width_multiplier", 0.25}, {"depth_multiplier", 0.25}, {"input_width", 64}, {"input_height", 32}});
    return k;
  }();
  return c;
}

EnvConfig Config(bool cameras) {
  EnvConfig c = test::PredictedSourcesEnvConfig(cameras);
  const Checkpoints& k = TinyCheckpoints();
  c.observation.perception.bev_model = k.bev_static;
  c.observation.perception.route_model = k.route;
  c.observation.perception.stop_model = k.stop;
  return c;
}

// A traffic "simulator" that only holds town01's map: enough for DrivingEnv's constructor,
// so the refusals below start no SUMO.
class MapOnlySim final : public TrafficSim {
 public:
  const RoadMap& map() const override { return town()->map; }
  std::shared_ptr<const TownModel> town() const override {
    static const auto t = std::make_shared<const TownModel>(ReadSumoNet(kTown01Net));
    return t;
  }
  const char* backend_name() const override { return "map-only"; }
  void Reset(std::uint64_t, const Route&, const EgoState&) override {}
  void SetEgo(const EgoState&, double) override {}
  void Step() override {}
  double SimSeconds() override { return 0; }
  void Read(WorldState&) override {}
  void SetPopulation(int, int) override {}
  void Population(int* v, int* p) override { *v = *p = 0; }
  std::vector<std::string> FindRoute(const std::string&, const std::string&) override { return {}; }
};

// The ConfigError message of building an env from `c` ("" when it builds).
std::string Refusal(const EnvConfig& c) {
  try {
    DrivingEnv env(c, std::make_unique<MapOnlySim>());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool Binary(const std::uint8_t* p, int n) {
  return std::all_of(p, p + n, [](std::uint8_t v) { return v == 0 || v == 255; });
}
bool Constant(const std::uint8_t* p, int n) {
  return std::all_of(p, p + n, [&](std::uint8_t v) { return v == p[0]; });
}

TEST(PredictedSources, FillEveryChannelFromTheModels) {
  EnvConfig c = Config(true);
  c.observation.perception.bev_model = TinyCheckpoints().bev_four;
  for (ChannelKey key :
       {ChannelKey::Road, ChannelKey::Lane, ChannelKey::Vehicles, ChannelKey::Pedestrians, ChannelKey::Route})
    c.observation.sources[key] = SourceKind::Predicted;
  c.observation.sources[ChannelKey::StopZone] = SourceKind::PredictedBinary;
  DrivingEnv env(c);
  ASSERT_NE(env.perception(), nullptr);
  EXPECT_TRUE(env.perception()->route_input_predicted());
  EXPECT_EQ(env.observation_channels(), 15);  // road 1, route 1, lane 1, vehicles 4, pedestrians 4, stop 4
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  const Observation& obs = env.Reset(1, route);
  ASSERT_EQ(obs.channels, 15);
  ASSERT_EQ(obs.bev.size(), 15u * kPlane);
  // Plane offsets in SPEC order: road 0, route 1, lane 2, vehicles 3-6, pedestrians 7-10, stop 11-14.
  auto plane = [&](int k) { return obs.bev.data() + k * kPlane; };
  // Episode start: the history is clamped, every vehicle plane is the current prediction.
  for (int k = 3; k < 6; ++k) EXPECT_TRUE(std::equal(plane(k), plane(k) + kPlane, plane(6)));

  const PerceptionStack& stack = *env.perception();
  std::vector<std::vector<std::uint8_t>> vehicles_now;  // per tick: the newest vehicle plane
  std::vector<Pose2> poses;                             // per tick: the estimated pose
  Autopilot ap;
  ap.Reset(1);
  for (int t = 0; t <= 30; ++t) {
    if (t > 0) env.Step(ap.Act(env));
    ASSERT_EQ(env.world().tick, t);
    for (int k = 0; k < 11; ++k) ASSERT_TRUE(Binary(plane(k), kPlane)) << "plane " << k << " tick " << t;
    for (int k = 11; k < 15; ++k) {
      ASSERT_TRUE(Constant(plane(k), kPlane)) << "stop plane " << k;
      ASSERT_TRUE(plane(k)[0] == 0 || plane(k)[0] == 255);
    }
    vehicles_now.emplace_back(plane(6), plane(6) + kPlane);
    poses.push_back(stack.pose());
    // The localiser follows the car (GNSS noise 0.3 m).
    EXPECT_LT((stack.pose().position() - env.world().ego.pose.position()).norm(), 1.0) << "tick " << t;
  }
  // The untrained model still predicts some vehicle pixels and not everywhere, or the
  // history check below would compare empty planes.
  const auto on = std::count(vehicles_now.back().begin(), vehicles_now.back().end(), 255);
  ASSERT_GT(on, 0);
  ASSERT_LT(on, kPlane);
  // History plane k at tick 30 is the prediction of tick 30 + history[k] + 1 warped from that
  // tick's estimated pose into this one's; the car has moved, so the oldest is not the newest.
  const int now = 30;
  std::vector<std::uint8_t> expected(kPlane);
  const BevSpec spec = DefaultBevSpec();
  for (int k = 0; k < 4; ++k) {
    const int then = now + spec.history[k] + 1;
    WarpBevPlane(spec, vehicles_now[then].data(), poses[then], poses[now], expected.data());
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), plane(3 + k))) << "history plane " << k;
  }
  ASSERT_GT((poses[now].position() - poses[0].position()).norm(), 1.0) << "the car should have moved";
  EXPECT_FALSE(std::equal(plane(3), plane(3) + kPlane, plane(6)));
}

// Provenance: with road and lane predicted, the planes are the BEV model's prediction on this
// tick's camera images (run again here, outside the env) and not the privileged planes of a GT
// env driven the same way (an untrained model errs almost everywhere). Catches the GT source
// being used in place of the model.
void ExpectPlanesFromTheModel(const std::string& model, const BevSpec& env_bev) {
  EnvConfig c = Config(true);
  c.observation.perception.bev_model = model;
  c.observation.sources[ChannelKey::Road] = c.observation.sources[ChannelKey::Lane] = SourceKind::Predicted;
  EnvConfig g = Config(true);  // the same world, GT planes
  DrivingEnv env(c), gt(g);
  auto task = LoadPerceptionModel(model, "bev");
  auto& bev = dynamic_cast<BevSegmentationTask&>(*task);
  bev.SetOutputGeometry(env_bev);
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  const Observation& obs = env.Reset(4, route);
  const Observation& gobs = gt.Reset(4, route);
  std::vector<std::uint8_t> want(2 * kPlane);
  int differ = 0;
  for (int t = 0; t < 4; ++t) {
    if (t > 0) {
      env.Step({0.5, 0.0});
      gt.Step({0.5, 0.0});
    }
    const CameraImages& cams = obs.cameras;
    ASSERT_EQ(cams.tick, t);
    bev.Predict({cams.rgb_of(0), cams.rgb_of(1), cams.rgb_of(2)}, want.data(), torch::kCPU);
    EXPECT_TRUE(std::equal(want.begin(), want.begin() + kPlane, obs.bev.data())) << "road, tick " << t;
    EXPECT_TRUE(std::equal(want.begin() + kPlane, want.end(), obs.bev.data() + 2 * kPlane)) << "lane, tick " << t;
    differ += !std::equal(obs.bev.data(), obs.bev.data() + kPlane, gobs.bev.data());
    differ += !std::equal(obs.bev.data() + 2 * kPlane, obs.bev.data() + 3 * kPlane, gobs.bev.data() + 2 * kPlane);
  }
  EXPECT_EQ(differ, 8) << "a predicted plane equals the GT plane";
}

TEST(PredictedSources, RoadAndLaneAreTheModelsNotTheGt) {
  ExpectPlanesFromTheModel(TinyCheckpoints().bev_static, DefaultBevSpec());
}

// The shipped static model (96 px at 2.5 px/m, resampled to this 192 px env) likewise: its
// road and lane planes are its own prediction and differ from the privileged planes.
TEST(PredictedSources, ShippedModelPlanesAreItsOwnNotTheGt) {
  const std::string shipped = std::string(SD_SOURCE_DIR) + "/experiments/models/bev_static.pt";
  if (!fs::exists(shipped)) GTEST_SKIP() << shipped << " is not in this checkout";
  ExpectPlanesFromTheModel(shipped, DefaultBevSpec());
}

// A model at the CPU expert's 96 px / 2.5 px/m serves a 192 px / 5 px/m env: its planes are
// resampled (nearest); an env over other metres is refused naming the key.
TEST(PredictedSources, CoarseModelIsResampledToTheEnvsGeometry) {
  ExpectPlanesFromTheModel(TinyCheckpoints().bev_coarse, DefaultBevSpec());
  EnvConfig c = Config(true);
  c.observation.perception.bev_model = TinyCheckpoints().bev_coarse;
  c.observation.sources[ChannelKey::Road] = SourceKind::Predicted;
  c.bev = ScaledBevSpec(96, 5.0);  // 19.2 m
  const std::string msg = Refusal(c);
  EXPECT_NE(msg.find("observation.road"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot be resampled"), std::string::npos) << msg;
}

TEST(PredictedSources, HeatmapPeaksAtTheNextTarget) {
  EnvConfig c = Config(false);  // the heatmap needs no camera
  c.observation.sources[ChannelKey::Route] = SourceKind::Heatmap;
  c.observation.perception.heatmap_sigma_m = 2.0;
  DrivingEnv env(c);
  EXPECT_EQ(env.observation_channels(), 15);  // the GT channels and the heatmap
  const Route route = BuildRoute(env.map(), kTown01Loop, "r");
  ASSERT_GE(route.targets.size(), 3u);
  // Start 12 m before the second target, so tracking moves on to the third within the test.
  const double start = std::max(0.0, route.targets[1].s - 12.0);
  const Observation& obs = env.Reset(2, route, start);
  const PerceptionStack& stack = *env.perception();
  const BevSpec spec = DefaultBevSpec();
  const std::uint8_t* heat = obs.bev.data() + 1 * kPlane;
  Autopilot ap;
  ap.Reset(2);
  int first = -1, last = -1;
  for (int t = 0; t < 70; ++t) {
    if (t > 0) env.Step(ap.Act(env));
    const int next = stack.next_target();
    ASSERT_GE(next, 0);
    if (first < 0) first = next;
    last = next;
    // The next target in the true ego frame, and where its peak must be.
    const Pose2& ego = env.world().ego.pose;
    const Vec2 truth = ToFrame(ego, route.targets[next].position);
    EXPECT_TRUE(truth.x() > -1.0 && truth.norm() > 2.0) << "tick " << t << ": target " << next << " is passed";
    if (next > 0) {
      const Vec2 prev = ToFrame(ego, route.targets[next - 1].position);
      EXPECT_TRUE(prev.x() < 1.0 || prev.norm() < 4.0) << "tick " << t << ": target " << next - 1 << " is not passed";
    }
    const cv::Point2f want = TargetHeatmapPeak(spec, truth.x(), truth.y());
    const auto* peak = std::max_element(heat, heat + kPlane);
    ASSERT_GT(*peak, 200) << "tick " << t;
    const int i = static_cast<int>(peak - heat);
    const double d = std::hypot(i % 192 - want.x, i / 192 - want.y);
    EXPECT_LT(d, 4.0) << "tick " << t << ": heatmap peak (" << i % 192 << ", " << i / 192 << "), target at (" << want.x
                      << ", " << want.y << ")";
    // Far from the peak the plane is 0 (4 sigma = 40 px).
    const int far_c = want.x < 96 ? 191 : 0, far_r = want.y < 96 ? 191 : 0;
    EXPECT_EQ(heat[far_r * 192 + far_c], 0);
  }
  EXPECT_EQ(first, 1);
  EXPECT_GE(last, 2) << "tracking never moved past the second target";
}

TEST(PredictedSources, RouteModelReadsGtPlanesWhenRoadAndLaneAreNotPredicted) {
  EnvConfig c = Config(false);  // no cameras: the route model reads the privileged road and lane
  c.observation.sources[ChannelKey::Route] = SourceKind::Predicted;
  DrivingEnv env(c);
  ASSERT_NE(env.perception(), nullptr);
  EXPECT_FALSE(env.perception()->route_input_predicted());
  EXPECT_EQ(env.observation_channels(), 15);
  const Observation& obs = env.Reset(3, BuildRoute(env.map(), kTown01Loop, "r"));
  for (int t = 0; t < 5; ++t) {
    if (t > 0) env.Step({0.5, 0.0});
    EXPECT_TRUE(Binary(obs.bev.data() + kPlane, kPlane)) << "tick " << t;
  }
  c.observation.sources[ChannelKey::Route] = SourceKind::Off;
  DrivingEnv gt_only(c, std::make_unique<MapOnlySim>());
  EXPECT_EQ(gt_only.perception(), nullptr);  // no predicted source, no models loaded
}

TEST(PredictedSources, RefuseWhatTheStackCannotServe) {
  auto expect = [](const EnvConfig& c, std::initializer_list<const char*> parts) {
    const std::string msg = Refusal(c);
    EXPECT_FALSE(msg.empty()) << "expected a ConfigError containing " << *parts.begin();
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg << "\n  (expected '" << p << "')";
  };
  EnvConfig c = Config(true);
  c.observation.sources[ChannelKey::Vehicles] = SourceKind::Predicted;  // the static model has no vehicle class
  expect(c, {"observation.vehicles", "vehicle", "four-class"});

  c = Config(false);
  c.observation.sources[ChannelKey::Road] = SourceKind::Predicted;
  expect(c, {"observation.road", "predicted needs the cameras", "set cameras.enabled: true"});
  c = Config(false);
  c.observation.sources[ChannelKey::StopZone] = SourceKind::PredictedBinary;
  expect(c, {"observation.stop_zone", "cameras.enabled: true"});

  c = Config(true);
  c.observation.sources[ChannelKey::Lane] = SourceKind::Predicted;
  c.observation.perception.bev_model = TinyCheckpoints().bev_other_rig;
  expect(c, {"observation.lane", "camera rig", "yaw_deg"});

  c = Config(true);
  c.observation.sources[ChannelKey::Road] = SourceKind::Predicted;
  c.observation.perception.bev_model = "/nonexistent/bev.pt";
  expect(c, {"observation.road", "/nonexistent/bev.pt", "observation.models.bev"});

  c = Config(true);
  c.observation.sources[ChannelKey::Road] = SourceKind::Heatmap;
  expect(c, {"observation.road", "allowed: gt, predicted, off"});
  c = Config(true);
  c.observation.sources[ChannelKey::Route] = SourceKind::PredictedBinary;
  expect(c, {"observation.route", "gt, predicted, heatmap, off"});
  c = Config(true);
  c.observation.sources[ChannelKey::StopZone] = SourceKind::Predicted;
  expect(c, {"observation.stop_zone", "predicted_binary"});

  // The factory refuses pairs that are not predicted sources (the env never passes them).
  PerceptionInputs in;
  GnssReading g;
  ImuReading imu;
  double speed = 0;
  CameraImages cams;
  MapOnlySim sim;
  in.gnss = &g;
  in.imu = &imu;
  in.speed = &speed;
  in.cameras = &cams;
  in.map = &sim.map();
  const PerceptionConfig defaults;
  auto stack = std::make_shared<PerceptionStack>(defaults, std::move(in));
  EXPECT_THROW(MakePredictedChannelSource(ChannelKey::Lane, SourceKind::Heatmap, stack), std::invalid_argument);
  EXPECT_THROW(MakePredictedChannelSource(ChannelKey::Road, SourceKind::Gt, stack), std::invalid_argument);
}

TEST(PredictedSources, WarpMovesThePlaneWithTheEgo) {
  const BevSpec spec = DefaultBevSpec();
  std::vector<std::uint8_t> src(kPlane, 0), dst(kPlane, 0);
  // A 3x3 blob 10 m ahead of the ego (row 152 - 50 = 102, col 96).
  for (int r = 101; r <= 103; ++r)
    for (int col = 95; col <= 97; ++col) src[r * 192 + col] = 255;
  const Pose2 from{100.0, 50.0, 0.5};
  // The ego drove 4 m forward: the blob is 6 m ahead, 20 px lower.
  Pose2 to = from;
  to.x += 4.0 * std::cos(from.yaw);
  to.y += 4.0 * std::sin(from.yaw);
  WarpBevPlane(spec, src.data(), from, to, dst.data());
  EXPECT_EQ(std::count(dst.begin(), dst.end(), 255), 9);
  EXPECT_EQ(dst[122 * 192 + 96], 255);
  EXPECT_EQ(dst[102 * 192 + 96], 0);
  // Turned 90 degrees left in place: what was ahead is now on the right (col 96 + 50).
  Pose2 turned = from;
  turned.yaw += kPi / 2;
  WarpBevPlane(spec, src.data(), from, turned, dst.data());
  EXPECT_EQ(dst[152 * 192 + 146], 255);
  EXPECT_EQ(std::count(dst.begin(), dst.end(), 255), 9);
  // The same pose copies.
  WarpBevPlane(spec, src.data(), from, from, dst.data());
  EXPECT_EQ(src, dst);
}

}  // namespace
}  // namespace sd
