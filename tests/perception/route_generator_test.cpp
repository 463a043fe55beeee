// RouteTask (the desired-route generator): it overfits a few synthetic T-junction frames where
// only the waypoints say left or right, its output has the route channel's shape and values,
// the waypoints reach the output through the waypoint MLP, IoU counting, and bad configs,
// checkpoints and datasets are refused by name.
#include "perception/route_generator.hpp"

#include <ATen/Parallel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/config_error.hpp"
#include "dataset/dataset_test_data.hpp"
#include "render/bev/bev_spec.hpp"

namespace sd {
namespace {

constexpr int kSize = 192, kPlane = kSize * kSize;

void FillRect(std::uint8_t* plane, int r0, int r1, int c0, int c1) {  // inclusive, clipped
  for (int r = std::max(0, r0); r <= std::min(kSize - 1, r1); ++r)
    for (int c = std::max(0, c0); c <= std::min(kSize - 1, c1); ++c) plane[r * kSize + c] = 255;
}

// One synthetic frame: a road straight ahead ending in a T junction whose centre line is at
// row `junction_row`, right-hand traffic (the ego, at col 96 row 152, drives in the right
// lane), and the route turning left or right there: a 16 px band along the lane centres. The
// targets are the junction and four points along the road it turns into (ego frame, m).
void TJunctionFrame(int junction_row, bool left, std::uint8_t* bev, float* targets) {
  std::memset(bev, 0, std::size_t{bev::kNumPlanes} * kPlane);
  std::uint8_t* road = bev + bev::kRoad * kPlane;
  std::uint8_t* route = bev + bev::kRoute * kPlane;
  std::uint8_t* lane = bev + bev::kLane * kPlane;
  FillRect(road, junction_row - 18, kSize - 1, 69, 104);               // the ego's road: lanes at cols 78, 96
  FillRect(road, junction_row - 18, junction_row + 17, 0, kSize - 1);  // the crossing road
  FillRect(lane, junction_row + 18, kSize - 1, 86, 87);                // centre line of the ego's road
  FillRect(lane, junction_row, junction_row + 1, 0, 68);               // centre lines of the crossing road
  FillRect(lane, junction_row, junction_row + 1, 105, kSize - 1);
  const int turn_row = left ? junction_row - 9 : junction_row + 9;  // right lane after the turn
  FillRect(route, turn_row, 152, 88, 103);
  if (left)
    FillRect(route, turn_row - 8, turn_row + 7, 0, 103);
  else
    FillRect(route, turn_row - 8, turn_row + 7, 88, kSize - 1);
  const float x_turn = (152 - turn_row) / 5.0f, side = left ? 1.0f : -1.0f;
  targets[0] = (152 - junction_row) / 5.0f;
  targets[1] = 0;
  for (int k = 1; k < 5; ++k) {
    targets[2 * k] = x_turn;
    targets[2 * k + 1] = side * (10.0f + 20.0f * (k - 1));
  }
}

// Junctions at three distances, each turned left and right: the road alone cannot tell.
Batch TJunctionBatch() {
  Batch b;
  const int rows[] = {40, 64, 88};
  b.size = 6;
  b.bev.resize(std::size_t{6} * bev::kNumPlanes * kPlane);
  b.target_ego.resize(6 * 10);
  for (int i = 0; i < 6; ++i)
    TJunctionFrame(rows[i / 2], i % 2 == 0, b.bev.data() + std::size_t(i) * bev::kNumPlanes * kPlane,
                   b.target_ego.data() + i * 10);
  return b;
}

nlohmann::json SmallConfig() {
  return {{"d_model", 32},        {"heads", 2},        {"self_layers", 1},
          {"cross_layers", 1},    {"input_stride", 4}, {"channels", {8, 16, 32}},
          {"target_noise_m", 0.0}};
}

TEST(RouteGenerator, OverfitsTJunctionsWhereOnlyTheWaypointsTellTheTurn) {
  // One thread: CTest runs tests side by side, and two OpenMP threads on a busy 2-core machine
  // ran this test 6x slower than one.
  at::set_num_threads(1);
  torch::manual_seed(0);
  auto task = MakeRouteTask(SmallConfig(), "test");
  const Batch b = TJunctionBatch();
  torch::optim::Adam opt(task->module()->parameters(), torch::optim::AdamOptions(3e-3));
  std::mt19937_64 rng(1);
  double first_loss = -1, loss = 0, iou = 0;
  int step = 0;
  for (; step < 200; ++step) {
    task->module()->train();
    TaskStats stats;
    torch::Tensor l = task->Loss(b, torch::kCPU, rng, stats);
    opt.zero_grad();
    l.backward();
    opt.step();
    loss = stats.at("loss");
    if (first_loss < 0) first_loss = loss;
    if (step % 10 == 9) {
      task->module()->eval();
      task->ResetMetrics();
      task->AccumulateMetrics(b, torch::kCPU);
      iou = task->Metrics()["iou"].get<double>();
      if (iou > 0.85 && loss < 0.2) break;
    }
  }
  EXPECT_LT(loss, 0.2) << "after " << step << " steps, first loss " << first_loss;
  EXPECT_GT(iou, 0.85) << "after " << step << " steps";
  const nlohmann::json m = task->Metrics();
  EXPECT_EQ(m["model"], "route");
  EXPECT_EQ(m["frames"], 6);
  EXPECT_GT(m["precision"].get<double>(), 0.85);
  EXPECT_GT(m["recall"].get<double>(), 0.85);
  EXPECT_DOUBLE_EQ(task->Score(m), m["iou"].get<double>());
  EXPECT_NE(task->MetricsTable().find("route IoU"), std::string::npos);

  // Run time: the drop-in channel turns the way the waypoints say.
  auto& route = dynamic_cast<RouteTask&>(*task);
  std::vector<std::uint8_t> out(kPlane);
  for (int i = 0; i < 2; ++i) {
    const std::uint8_t* bev = b.bev.data() + std::size_t(i) * bev::kNumPlanes * kPlane;
    route.Predict(bev + bev::kRoad * kPlane, bev + bev::kLane * kPlane, b.target_ego.data() + i * 10, out.data(),
                  torch::kCPU);
    EXPECT_TRUE(std::all_of(out.begin(), out.end(), [](std::uint8_t v) { return v == 0 || v == 255; }));
    const std::uint8_t* label = bev + bev::kRoute * kPlane;
    int agree = 0;
    for (int p = 0; p < kPlane; ++p) agree += (out[p] > 0) == (label[p] > 0);
    EXPECT_GT(agree, 0.97 * kPlane) << (i == 0 ? "left" : "right") << " turn";
    // Row 31 (the turn of the junction at row 40) far left / far right of the ego's road.
    const bool left = i == 0;
    EXPECT_EQ(out[31 * kSize + 10] > 0, left);
    EXPECT_EQ(out[49 * kSize + 180] > 0, !left);
  }
}

TEST(RouteGenerator, OutputIsOneRoutePlaneAndTheWaypointsReachIt) {
  torch::manual_seed(0);
  RouteTask task(ReadRouteConfig(SmallConfig(), "test"), "test");
  const Batch b = TJunctionBatch();
  const torch::Tensor planes = RouteInputPlanes(b.bev.data() + bev::kRoad * kPlane, b.bev.data() + bev::kLane * kPlane,
                                                std::int64_t{bev::kNumPlanes} * kPlane, b.size, kSize, torch::kCPU);
  ASSERT_EQ(planes.sizes(), (std::vector<std::int64_t>{6, 2, kSize, kSize}));
  EXPECT_EQ(planes.max().item<float>(), 1.0f);
  EXPECT_EQ(planes.min().item<float>(), 0.0f);
  const torch::Tensor targets = torch::from_blob(const_cast<float*>(b.target_ego.data()), {6, 5, 2}).clone();

  task.module()->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor out = task.Forward(planes, targets);
  EXPECT_EQ(out.sizes(), (std::vector<std::int64_t>{6, 1, kSize, kSize}));
  // Frames 0 and 1 share the road and differ only in the waypoints.
  const double diff = (out[0] - out[1]).abs().max().item<double>();
  EXPECT_GT(diff, 1e-5) << "the waypoints change the output";
  const torch::Tensor moved = task.Forward(planes, targets + 3.0);
  EXPECT_GT((moved - out).abs().max().item<double>(), 1e-4);
}

TEST(RouteGenerator, TheLossGivesTheWaypointMlpGradients) {
  torch::manual_seed(0);
  auto task = MakeRouteTask(SmallConfig(), "test");
  task->module()->train();
  std::mt19937_64 rng(2);
  TaskStats stats;
  task->Loss(TJunctionBatch(), torch::kCPU, rng, stats).backward();
  EXPECT_GT(stats.at("bce"), 0.0);
  int waypoint_params = 0;
  for (const auto& p : task->module()->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    if (p.key().rfind("waypoint_mlp.", 0) == 0) {
      ++waypoint_params;
      EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
    }
  }
  EXPECT_EQ(waypoint_params, 6) << "three linear layers, weights and biases";
}

TEST(RouteGenerator, NoiseAugmentationDrawsFromTheGivenGenerator) {
  nlohmann::json cfg = SmallConfig();
  cfg["target_noise_m"] = 1.0;
  cfg["shift_m"] = 1.0;
  auto task = MakeRouteTask(cfg, "test");
  task->module()->eval();  // no batch-norm updates: the loss depends on the draws only
  const Batch b = TJunctionBatch();
  TaskStats s;
  std::mt19937_64 a(5), a2(5), c(6);
  torch::NoGradGuard no_grad;
  const double la = task->Loss(b, torch::kCPU, a, s).item<double>();
  const double la2 = task->Loss(b, torch::kCPU, a2, s).item<double>();
  const double lc = task->Loss(b, torch::kCPU, c, s).item<double>();
  EXPECT_DOUBLE_EQ(la, la2);
  EXPECT_NE(la, lc);
}

TEST(RouteGenerator, CountsOverlapOfHandMadeMasks) {
  torch::Tensor pred = torch::zeros({1, 1, 10, 10}, torch::kBool), label = torch::zeros({1, 1, 10, 10}, torch::kBool);
  pred.narrow(2, 0, 4).fill_(true);   // rows 0-3: 40 px
  label.narrow(2, 2, 4).fill_(true);  // rows 2-5: 40 px, 20 shared
  MaskCounts m = CountMaskOverlap(pred, label);
  EXPECT_EQ(m.tp, 20);
  EXPECT_EQ(m.fp, 20);
  EXPECT_EQ(m.fn, 20);
  EXPECT_DOUBLE_EQ(m.iou(), 20.0 / 60.0);
  EXPECT_DOUBLE_EQ(m.precision(), 0.5);
  EXPECT_DOUBLE_EQ(m.recall(), 0.5);
  MaskCounts total = m;
  total += CountMaskOverlap(label, label);  // a perfect frame: 40 more true positives
  EXPECT_DOUBLE_EQ(total.iou(), 60.0 / 100.0);
  const MaskCounts none = CountMaskOverlap(torch::zeros({4}), torch::zeros({4}));
  EXPECT_DOUBLE_EQ(none.iou(), 1.0);
  const MaskCounts missed = CountMaskOverlap(torch::zeros({4}), torch::ones({4}));
  EXPECT_DOUBLE_EQ(missed.iou(), 0.0);
  EXPECT_DOUBLE_EQ(missed.recall(), 0.0);
}

TEST(RouteGenerator, RefusesUnknownKeysAndBadValuesByName) {
  auto key_of = [](const nlohmann::json& cfg) {
    try {
      MakeRouteTask(cfg, "route.yaml");
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "route.yaml");
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of({{"d_model", 64}, {"dmodel", 64}}), "model.dmodel");
  EXPECT_EQ(key_of({{"d_model", 64}, {"heads", 5}}), "model.heads");
  EXPECT_EQ(key_of({{"channels", {16, 32, 64, 128, 256, 512, 1024}}}), "model.channels");
  EXPECT_EQ(key_of({{"threshold", 1.5}}), "model.threshold");
  EXPECT_EQ(key_of({{"d_model", "big"}}), "model.d_model");
  EXPECT_EQ(key_of(SmallConfig()), "(accepted)");
  // Every resolved key is in the meta.
  const nlohmann::json meta = MakeRouteTask({}, "x")->ModelMeta();
  EXPECT_EQ(meta["config"]["d_model"], RouteConfig{}.d_model);
  EXPECT_EQ(meta["config"].size(), 14u);
  EXPECT_EQ(meta["bev"], (nlohmann::json{{"height", 192}, {"width", 192}, {"pixels_per_meter", 5.0}}));
}

// A one-episode dataset of `b`'s frames (192 px BEV at 5 px/m) in `dir`.
void WriteTJunctionDataset(const std::filesystem::path& dir, const Batch& b) {
  EpisodeMeta m = sd_test::SmallMeta(0);
  m.bev_height = m.bev_width = kSize;
  EpisodeWriter w((dir / EpisodeFileName(0)).string(), m);
  std::mt19937_64 rng(1);
  for (int i = 0; i < b.size; ++i) {
    DatasetFrame f = sd_test::RandomFrame(rng, i);
    const auto* bev = b.bev.data() + std::size_t(i) * bev::kNumPlanes * kPlane;
    f.bev.assign(bev, bev + std::size_t{bev::kNumPlanes} * kPlane);
    w.Append(f);
  }
  m.end = "completed";
  w.Finish(m);
}

// A model at 96 px / 2.5 px/m (the CPU policy's BEV) learns from the dataset's 192 px frames,
// downsampled by OrPool, and runs in a 192 px env: the plane it writes has the env's size and
// turns the way the waypoints say.
TEST(RouteGenerator, AHalfResolutionModelLearnsFromFullResolutionFramesAndRunsInEitherEnv) {
  at::set_num_threads(1);
  torch::manual_seed(0);
  nlohmann::json config = SmallConfig();
  config["bev_size"] = 96;
  config["bev_pixels_per_meter"] = 2.5;
  config["input_stride"] = 2;
  RouteTask task(ReadRouteConfig(config, "test"), "test");
  EXPECT_EQ(task.ModelMeta()["bev"], (nlohmann::json{{"height", 96}, {"width", 96}, {"pixels_per_meter", 2.5}}));
  const Batch b = TJunctionBatch();
  std::mt19937_64 rng(1);
  TaskStats stats;
  EXPECT_THROW(task.Loss(b, torch::kCPU, rng, stats), std::invalid_argument) << "192 px frames before CheckDataset";
  const auto dir = sd_test::FreshDir("route_half");
  WriteTJunctionDataset(dir, b);
  task.CheckDataset(DatasetReader(dir.string(), "all", true));

  torch::optim::Adam opt(task.module()->parameters(), torch::optim::AdamOptions(3e-3));
  double iou = 0;
  for (int step = 0; step < 200 && iou <= 0.85; ++step) {
    task.module()->train();
    torch::Tensor l = task.Loss(b, torch::kCPU, rng, stats);
    opt.zero_grad();
    l.backward();
    opt.step();
    if (step % 10 == 9) {
      task.module()->eval();
      task.ResetMetrics();
      task.AccumulateMetrics(b, torch::kCPU);
      iou = task.Metrics()["iou"].get<double>();
    }
  }
  EXPECT_GT(iou, 0.85) << "against the OrPool-ed labels";

  task.UseObservation(DefaultBevSpec(), "observation.route");
  EXPECT_EQ(task.observation_size(), kSize);
  std::vector<std::uint8_t> out(kPlane, 7);
  for (int i = 0; i < 2; ++i) {
    const std::uint8_t* bev = b.bev.data() + std::size_t(i) * bev::kNumPlanes * kPlane;
    task.Predict(bev + bev::kRoad * kPlane, bev + bev::kLane * kPlane, b.target_ego.data() + i * 10, out.data(),
                 torch::kCPU);
    EXPECT_TRUE(std::all_of(out.begin(), out.end(), [](std::uint8_t v) { return v == 0 || v == 255; }));
    EXPECT_EQ(out[31 * kSize + 10] > 0, i == 0) << "left turn";
    EXPECT_EQ(out[49 * kSize + 180] > 0, i != 0) << "right turn";
  }
  task.UseObservation(ScaledBevSpec(96, 2.5), "observation.route");
  EXPECT_EQ(task.observation_size(), 96);
  EXPECT_THROW(task.UseObservation(ScaledBevSpec(128, 5.0), "observation.route"), ConfigError);
}

TEST(RouteGenerator, RefusesACheckpointOfAnotherShapeNamingTheKey) {
  auto task = MakeRouteTask(SmallConfig(), "test");
  const nlohmann::json ours = task->ModelMeta();
  EXPECT_NO_THROW(task->CheckCompatible(ours, "route.pt"));
  nlohmann::json other_training = ours;
  other_training["config"]["pos_weight"] = 3.0;
  other_training["config"]["threshold"] = 0.4;
  EXPECT_NO_THROW(task->CheckCompatible(other_training, "route.pt")) << "training-only and run-time keys may differ";
  nlohmann::json wider = ours;
  wider["config"]["d_model"] = 128;
  try {
    task->CheckCompatible(wider, "route.pt");
    FAIL() << "accepted a checkpoint with another d_model";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "route.pt");
    EXPECT_EQ(e.key(), "model.d_model");
    EXPECT_NE(e.problem().find("128"), std::string::npos) << e.problem();
  }
  nlohmann::json other_bev = ours;
  other_bev["bev"]["pixels_per_meter"] = 2.5;
  EXPECT_THROW(task->CheckCompatible(other_bev, "route.pt"), ConfigError);
}

TEST(RouteGenerator, RefusesDatasetsWithoutTheRoutePlanesOrAnotherGeometry) {
  auto task = MakeRouteTask(SmallConfig(), "test");
  auto refused_key = [&](const std::string& dir) {
    DatasetReader reader(dir, "all", true);
    try {
      task->CheckDataset(reader);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), dir);
      return e.key();
    }
    return std::string("(accepted)");
  };
  // The synthetic dataset's BEV is 16x16.
  const auto small = sd_test::FreshDir("route_geometry");
  sd_test::WriteSmallDataset(small, 1, 2);
  EXPECT_EQ(refused_key(small.string()), "model.bev_size");
  // Two planes only: no lane plane.
  const auto two = sd_test::FreshDir("route_planes");
  EpisodeMeta m = sd_test::SmallMeta(0);
  m.bev_planes = 2;
  {
    EpisodeWriter w((two / EpisodeFileName(0)).string(), m);
    std::mt19937_64 rng(1);
    DatasetFrame f = sd_test::RandomFrame(rng, 0);
    f.bev.resize(2 * 16 * 16);
    w.Append(f);
    m.end = "completed";
    w.Finish(m);
  }
  EXPECT_EQ(refused_key(two.string()), "bev_planes");
}

}  // namespace
}  // namespace sd
