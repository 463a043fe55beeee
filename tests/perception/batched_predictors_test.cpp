// BatchedPredictors (perception/batched_predictors.hpp): N requests in one forward pass give,
// request for request, the outputs of the models' own batch-1 run time (BevSegmentationTask::
// Predict, RouteTask::Predict, StopTask::Probability) on the same inputs; requests differ, so
// the outputs do too; and a config that needs cameras without them is refused by key.
#include "perception/batched_predictors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "core/config_error.hpp"
#include "perception/bev_segmentation.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/perception_task_factory.hpp"
#include "perception/route_generator.hpp"
#include "perception/stop_classifier.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kN = 3;
constexpr std::size_t kPlane = 192 * 192, kImages = 3 * 160 * 320 * 3;

// Tiny untrained checkpoints (fast), written once into this process's temp folder.
const PerceptionConfig& TinyModels() {
  static const PerceptionConfig c = [] {
    const fs::path dir = sd_test::TestTempPath("batched_predictors");
    fs::create_directories(dir);
    torch::manual_seed(1);
    auto save = [&](const char* name, const char* type, const json& config) {
      auto task = MakePerceptionTask(type, config, "batched_predictors_test");
      if (std::string(type) == "stop") {
        torch::NoGradGuard no_grad;  // an untrained head says exactly 0.5 for every image
        for (auto& p : task->module()->parameters()) p.add_(torch::randn_like(p) * 0.2);
      }
      if (std::string(type) == "bev") {
        torch::NoGradGuard no_grad;  // masks that vary over the plane (as predicted_sources_env.hpp)
        for (auto& p : task->module()->named_parameters()) {
          if (p.key() == "head.weight") p.value().normal_(0.0, 1.0);
          if (p.key() == "head.bias") p.value().fill_(-0.1);
        }
      }
      const std::string path = (dir / name).string();
      SavePerceptionCheckpoint(path, *task, nullptr, json::object());
      return path;
    };
    PerceptionConfig k;
    k.bev_model = save("bev.pt", "bev",
                       {{"classes", {"road", "lane"}},
                        {"input_width", 128},
                        {"input_height", 64},
                        {"encoder_channels", {8, 8, 16, 16}},
                        {"decoder_channels", {8, 16, 16}},
                        {"coarse_channels", 8},
                        {"fine_channels", 8}});
    k.route_model = save("route.pt", "route", {{"d_model", 16}, {"heads", 2}, {"channels", {8, 8, 16}}});
    k.stop_model =
        save("stop.pt", "stop",
             {{"width_multiplier", 0.25}, {"depth_multiplier", 0.25}, {"input_width", 64}, {"input_height", 32}});
    return k;
  }();
  return c;
}

std::vector<std::uint8_t> Noise(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) b = static_cast<std::uint8_t>(rng() & 0xff);
  return v;
}

TEST(BatchedPredictors, CameraModelsMatchTheirBatchOneRunTime) {
  PredictorUse use;
  use.bev = use.stop = true;
  BatchedPredictors batched(TinyModels(), DefaultCameraRig(), DefaultBevSpec(), use);
  ASSERT_EQ(batched.bev_classes(), 2);
  std::vector<std::vector<std::uint8_t>> images, planes(kN, std::vector<std::uint8_t>(2 * kPlane));
  std::vector<const std::uint8_t*> in;
  std::vector<std::uint8_t*> out;
  std::vector<float> p(kN, -1.f);
  std::vector<float*> pp;
  for (int k = 0; k < kN; ++k) images.push_back(Noise(kImages, 10 + k));
  for (int k = 0; k < kN; ++k) {
    in.push_back(images[k].data());
    out.push_back(planes[k].data());
    pp.push_back(&p[k]);
  }
  batched.RunBev(in, out);
  batched.RunStop(in, pp);

  auto bev = LoadPerceptionModel(TinyModels().bev_model, "bev", torch::kCPU);
  auto stop = LoadPerceptionModel(TinyModels().stop_model, "stop", torch::kCPU);
  auto& bev_task = dynamic_cast<BevSegmentationTask&>(*bev);
  auto& stop_task = dynamic_cast<StopTask&>(*stop);
  for (int k = 0; k < kN; ++k) {
    std::vector<std::uint8_t> one(2 * kPlane);
    const std::size_t img = kImages / 3;
    bev_task.Predict({in[k], in[k] + img, in[k] + 2 * img}, one.data(), torch::kCPU);
    EXPECT_EQ(std::memcmp(one.data(), out[k], one.size()), 0) << "request " << k;
    EXPECT_FLOAT_EQ(p[k], stop_task.Probability(in[k], 320, 160, torch::kCPU)) << "request " << k;  // front: camera 0
  }
  EXPECT_NE(std::memcmp(out[0], out[1], 2 * kPlane), 0);  // different images, different masks
  EXPECT_NE(p[0], p[1]);
}

TEST(BatchedPredictors, RouteModelMatchesItsBatchOneRunTime) {
  PredictorUse use;
  use.route = true;
  BatchedPredictors batched(TinyModels(), std::nullopt, DefaultBevSpec(), use);
  std::vector<std::vector<std::uint8_t>> road, lane, route(kN, std::vector<std::uint8_t>(kPlane));
  std::vector<std::vector<float>> targets;
  std::vector<const std::uint8_t*> r, l;
  std::vector<const float*> t;
  std::vector<std::uint8_t*> out;
  for (int k = 0; k < kN; ++k) {
    road.push_back(Noise(kPlane, 20 + k));
    lane.push_back(Noise(kPlane, 30 + k));
    targets.push_back({5.f + k, 0.f, 10.f, 1.f * k, 15.f, -2.f, 20.f, 0.f, 25.f, 3.f});
  }
  for (int k = 0; k < kN; ++k) {
    r.push_back(road[k].data());
    l.push_back(lane[k].data());
    t.push_back(targets[k].data());
    out.push_back(route[k].data());
  }
  batched.RunRoute(r, l, t, out);
  auto task = LoadPerceptionModel(TinyModels().route_model, "route", torch::kCPU);
  auto& route_task = dynamic_cast<RouteTask&>(*task);
  for (int k = 0; k < kN; ++k) {
    std::vector<std::uint8_t> one(kPlane);
    route_task.Predict(r[k], l[k], t[k], one.data(), torch::kCPU);
    EXPECT_EQ(std::memcmp(one.data(), out[k], kPlane), 0) << "request " << k;
  }
}

TEST(BatchedPredictors, CameraModelsWithoutCamerasAreRefusedByKey) {
  PredictorUse use;
  use.stop = true;
  try {
    BatchedPredictors batched(TinyModels(), std::nullopt, DefaultBevSpec(), use);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("observation.stop_zone"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cameras.enabled"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sd
