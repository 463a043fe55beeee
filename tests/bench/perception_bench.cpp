// Google Benchmark: training step and per-tick inference of the learned predictors on this CPU
// (synthetic inputs of the real shapes: three 320 x 160 cameras, 192 x 192 BEV). Threads follow
// SD_TORCH_THREADS (default 2). Run: build/tests/bench_perception [--benchmark_filter=Bev]
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>
#include <random>

#include "perception/bev_segmentation.hpp"
#include "perception/perception_task_factory.hpp"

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

}  // namespace
