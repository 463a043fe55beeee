// Google Benchmark: training step and per-tick inference of the learned predictors on this CPU
// (synthetic inputs of the real shapes: three 320 x 160 cameras, 192 x 192 BEV). Threads follow
// SD_TORCH_THREADS (default 2). Run: build/tests/bench_perception [--benchmark_filter=Bev]
// On a real dataset (each skipped, with the reason, when its variable is unset):
//   SD_STOP_BENCH=<dataset dir>: the stop classifier's training step (batch 32 of the train
//     split, after a warm-up step) at 224 x 112 and 320 x 160, and its inference per image;
//     SD_STOP_BENCH_WIDTH=<multiplier> overrides the classifier's width multiplier.
//   SD_PREDICTOR_MODELS=<models dir> (e.g. experiments/models): the shipped bev_static.pt,
//     route.pt and stop.pt run through BatchedPredictors at batch 1, 4 and 8 (the requests of
//     that many envs in one forward pass); env_ticks_per_s is requests served per second. The
//     route model runs at its own BEV geometry (its checkpoint's `bev` record, e.g. 96 px).
//   SD_LOCALIZATION_DATASET=<dataset dir>: the localiser's evaluation on the validation split,
//     with simulated (/0) and recorded (/1) sensors; its table and JSON are printed.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/batched_predictors.hpp"
#include "perception/bev_segmentation.hpp"
#include "perception/dataset/batch_loader.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "perception/localization_eval.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/perception_task_factory.hpp"
#include "perception/stop_classifier.hpp"

namespace {

void SetThreads() {
  const char* t = std::getenv("SD_TORCH_THREADS");
  at::set_num_threads(t ? std::atoi(t) : 2);
}

sd::Batch SyntheticBatch(int n, int cams, std::mt19937_64& rng) {
  sd::Batch b;
  b.size = n;
  b.rgb.resize(static_cast<std::size_t>(n) * cams * 160 * 320 * 3);
  for (auto& v : b.rgb) v = static_cast<std::uint8_t>(rng() & 0xff);
  b.bev.assign(static_cast<std::size_t>(n) * 15 * 192 * 192, 0);
  for (std::size_t i = 0; i < b.bev.size(); i += 7) b.bev[i] = 255;
  b.target_ego.assign(static_cast<std::size_t>(n) * 10, 5.f);
  b.red_light.assign(n, 1);
  return b;
}

nlohmann::json BevConfig(int classes) {
  nlohmann::json c = nlohmann::json::object();
  if (classes == 4) c["classes"] = {"road", "lane", "vehicle", "pedestrian"};
  return c;
}

void BM_BevTrainStep(benchmark::State& state) {
  SetThreads();
  const int batch = static_cast<int>(state.range(0));
  auto task = sd::MakePerceptionTask("bev", BevConfig(static_cast<int>(state.range(1))), "bench");
  torch::optim::Adam opt(task->module()->parameters(), torch::optim::AdamOptions(1e-3));
  std::mt19937_64 rng(1);
  const sd::Batch b = SyntheticBatch(batch, 3, rng);
  task->module()->train();
  for (auto _ : state) {
    sd::TaskStats stats;
    opt.zero_grad();
    task->Loss(b, torch::kCPU, rng, stats).backward();
    opt.step();
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(batch) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BevTrainStep)->Args({8, 2})->Args({8, 4})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BevInference(benchmark::State& state) {
  SetThreads();
  auto task = sd::MakePerceptionTask("bev", BevConfig(static_cast<int>(state.range(0))), "bench");
  auto& bev = dynamic_cast<sd::BevSegmentationTask&>(*task);
  task->module()->eval();
  std::mt19937_64 rng(2);
  const sd::Batch b = SyntheticBatch(1, 3, rng);
  const std::size_t img = 160 * 320 * 3;
  std::vector<const std::uint8_t*> images = {b.rgb.data(), b.rgb.data() + img, b.rgb.data() + 2 * img};
  std::vector<std::uint8_t> planes(static_cast<std::size_t>(state.range(0)) * 192 * 192);
  for (auto _ : state) bev.Predict(images, planes.data(), torch::kCPU);
}
BENCHMARK(BM_BevInference)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

// Two training batches (32 frames each, no BEV) of the dataset in `dir`.
struct StopBenchData {
  explicit StopBenchData(const std::string& dir) : reader(dir, "train", true) {
    sd::BatchLoaderOptions opt;
    opt.batch_size = 32;
    opt.with_bev = false;
    opt.seed = 1;
    sd::BatchLoader loader(reader, opt);
    loader.StartEpoch(0);
    for (auto& b : batches)
      if (!loader.Next(b)) throw std::runtime_error(dir + ": fewer than two batches of 32 training frames");
  }
  sd::DatasetReader reader;
  std::vector<sd::Batch> batches = std::vector<sd::Batch>(2);
};

// A stop classifier of input `width` x `height` (SD_STOP_BENCH_WIDTH: its width multiplier),
// checked against `reader`.
std::unique_ptr<sd::StopTask> StopTaskFor(int width, int height, const sd::DatasetReader& reader) {
  torch::manual_seed(0);
  nlohmann::json cfg = {{"input_width", width}, {"input_height", height}};
  if (const char* wm = std::getenv("SD_STOP_BENCH_WIDTH")) cfg["width_multiplier"] = std::atof(wm);
  auto task = std::make_unique<sd::StopTask>(sd::StopConfig::FromJson(cfg, "bench"));
  task->CheckDataset(reader);
  return task;
}

std::int64_t CountParameters(torch::nn::Module& m) {
  std::int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

// The dataset of $SD_STOP_BENCH and a stop classifier of the benchmark's (width, height)
// arguments; null (the benchmark skipped) when the variable is unset.
struct StopBench {
  StopBenchData data;
  std::unique_ptr<sd::StopTask> task;
  explicit StopBench(const benchmark::State& state, const char* dir)
      : data(dir), task(StopTaskFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), data.reader)) {}
};

std::unique_ptr<StopBench> MakeStopBench(benchmark::State& state) {
  const char* dir = std::getenv("SD_STOP_BENCH");
  if (dir == nullptr) {
    state.SkipWithError("set SD_STOP_BENCH=<dataset dir> to measure");
    return nullptr;
  }
  SetThreads();
  return std::make_unique<StopBench>(state, dir);
}

void BM_StopTrainStep(benchmark::State& state) {
  const auto bench = MakeStopBench(state);
  if (!bench) return;
  const StopBenchData& data = bench->data;
  sd::StopTask& task = *bench->task;
  torch::optim::Adam adam(task.module()->parameters(), torch::optim::AdamOptions(1e-4));
  std::mt19937_64 rng(0);
  sd::TaskStats stats;
  task.module()->train();
  auto step = [&](const sd::Batch& b) {
    adam.zero_grad();
    task.Loss(b, torch::kCPU, rng, stats).backward();
    adam.step();
  };
  step(data.batches[0]);  // warm-up
  std::size_t i = 1;
  for (auto _ : state) step(data.batches[i++ % 2]);
  state.counters["samples_per_s"] = benchmark::Counter(32.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["params"] = static_cast<double>(CountParameters(*task.module()));
  state.counters["width_multiplier"] = task.config().width_multiplier;
}
BENCHMARK(BM_StopTrainStep)->Args({224, 112})->Args({320, 160})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StopInference(benchmark::State& state) {
  const auto bench = MakeStopBench(state);
  if (!bench) return;
  const StopBenchData& data = bench->data;
  sd::StopTask& task = *bench->task;
  task.module()->eval();
  const sd::EpisodeMeta& meta = data.reader.episode_meta(0);
  const std::size_t image = static_cast<std::size_t>(meta.camera_width) * meta.camera_height * 3;
  const std::size_t cams = meta.camera_names.size();
  const std::uint8_t* rgb = data.batches[0].rgb.data();
  task.Probability(rgb, meta.camera_width, meta.camera_height, torch::kCPU);  // warm-up
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        task.Probability(rgb + (i++ % 32) * cams * image, meta.camera_width, meta.camera_height, torch::kCPU));
}
BENCHMARK(BM_StopInference)->Args({224, 112})->Args({320, 160})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LocalizationEval(benchmark::State& state) {
  const char* dir = std::getenv("SD_LOCALIZATION_DATASET");
  if (dir == nullptr) return state.SkipWithError("set SD_LOCALIZATION_DATASET=<dataset dir> to measure");
  const sd::DatasetReader reader(dir, "validation", true);
  sd::LocalizationEvalConfig cfg;
  cfg.use_recorded_sensors = state.range(0) == 1;
  sd::LocalizationResult r;
  for (auto _ : state) r = sd::EvaluateLocalization(reader, cfg);
  std::printf("%s%s\n", r.Table().c_str(), r.ToJson().dump().c_str());
  state.counters["frames"] = static_cast<double>(r.frames);
  state.counters["rmse_m"] = r.rmse_m;
  state.counters["gnss_rmse_m"] = r.gnss_rmse_m;
  state.counters["yaw_rmse_rad"] = r.yaw_rmse_rad;
}
BENCHMARK(BM_LocalizationEval)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

namespace {

// The BEV geometry of a route checkpoint (its meta.model.bev record).
sd::BevSpec RouteModelSpec(const std::string& path) {
  const nlohmann::json bev = sd::ReadPerceptionMeta(path).at("model").at("bev");
  return sd::ScaledBevSpec(bev.at("width").get<int>(), bev.at("pixels_per_meter").get<double>());
}

// The shipped predictors of SD_PREDICTOR_MODELS for one model kind (0 BEV, 1 route, 2 stop);
// `spec` is set to the geometry they run at.
std::unique_ptr<sd::BatchedPredictors> ShippedPredictors(benchmark::State& state, int kind, sd::BevSpec& spec) {
  const char* dir = std::getenv("SD_PREDICTOR_MODELS");
  if (dir == nullptr) {
    state.SkipWithError("set SD_PREDICTOR_MODELS=<models dir> to measure");
    return nullptr;
  }
  sd::PerceptionConfig c;
  c.bev_model = std::string(dir) + "/bev_static.pt";
  c.route_model = std::string(dir) + "/route.pt";
  c.stop_model = std::string(dir) + "/stop.pt";
  sd::PredictorUse use;
  use.bev = kind == 0;
  use.route = kind == 1;
  use.stop = kind == 2;
  spec = kind == 1 ? RouteModelSpec(c.route_model) : sd::DefaultBevSpec();
  return std::make_unique<sd::BatchedPredictors>(c, sd::DefaultCameraRig(), spec, use);
}

void BM_BatchedPredictor(benchmark::State& state) {
  SetThreads();
  const int kind = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  sd::BevSpec spec;
  auto models = ShippedPredictors(state, kind, spec);
  if (!models) return;
  std::mt19937_64 rng(3);
  const sd::Batch b = SyntheticBatch(n, 3, rng);  // n requests: 3 images, the BEV planes, targets
  const std::size_t img = 3 * 160 * 320 * 3, bev = 15 * 192 * 192, plane = spec.plane_size();
  std::vector<const std::uint8_t*> images, road, lane;
  std::vector<const float*> targets;
  std::vector<std::vector<std::uint8_t>> out(n, std::vector<std::uint8_t>(4 * 192 * 192));
  std::vector<std::uint8_t*> planes;
  std::vector<float> p(n);
  std::vector<float*> pp;
  for (int k = 0; k < n; ++k) {
    images.push_back(b.rgb.data() + k * img);
    road.push_back(b.bev.data() + k * bev);
    lane.push_back(b.bev.data() + k * bev + 2 * plane);  // planes of spec's size (synthetic content)
    targets.push_back(b.target_ego.data() + k * 10);
    planes.push_back(out[k].data());
    pp.push_back(&p[k]);
  }
  for (auto _ : state) {
    if (kind == 0) models->RunBev(images, planes);
    if (kind == 1) models->RunRoute(road, lane, targets, planes);
    if (kind == 2) models->RunStop(images, pp);
  }
  state.counters["env_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
// Args: model (0 BEV static, 1 route, 2 stop), requests per forward pass.
BENCHMARK(BM_BatchedPredictor)
    ->ArgsProduct({{0, 1, 2}, {1, 4, 8}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
