// Google Benchmark: one DrivingEnv tick on town01.
//   BM_PrivilegedEnvStep: dynamics, SUMO (libsumo) with 0, 60 or 150 vehicles and 60
//     pedestrians, monitors, the 15-plane BEV, sensors, reward; the autopilot driving.
//   BM_PredictedSourcesEnvStep/<case>: the same tick with each predicted channel source
//     against the all-gt baseline (the label names the case; 10 vehicles, 10 pedestrians over
//     libtraci, low-detail cameras, 2 torch threads, a constant action, 30 ticks after 3 of
//     warm-up). The models are the shipped ones of the source tree (experiments/models/) where
//     they exist, else untrained ones of the shipped configs' sizes, written to a scratch folder
//     under the temp directory and removed at exit.
// No data path is read from the environment.
//   build/tests/bench_env [--benchmark_filter=Predicted]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/route_builder.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"
#include "tests/rl/predicted_sources_env.hpp"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

void BM_PrivilegedEnvStep(benchmark::State& state) {
  sd::EnvConfig c;
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";
  c.traffic.vehicles = static_cast<int>(state.range(0));
  c.traffic.pedestrians = 60;
  c.monitors = sd::DefaultLeaderboardMonitors();
  sd::DrivingEnv env(c);
  const sd::Route route = sd::BuildRoute(env.map(), {"A0B0", "B0B1", "B1B2", "B2A2", "A2A1"}, "bench");
  sd::Autopilot autopilot;
  std::uint64_t seed = 0;
  autopilot.Reset(seed);
  env.Reset(seed, route);
  for (auto _ : state) {
    const auto action = autopilot.Act(env);
    const sd::StepResult r = env.Step(action);
    if (r.terminated || r.truncated) {
      state.PauseTiming();
      autopilot.Reset(++seed);
      env.Reset(seed, route);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PrivilegedEnvStep)->Arg(0)->Arg(60)->Arg(150)->Unit(benchmark::kMicrosecond);

// The models the predicted-source cases run: shipped, or untrained of the same sizes.
struct SourceModels {
  std::string bev_four, bev_static, route, stop;
};

// The shipped checkpoint `name`, else an untrained `type` one of `config` written to `dir`.
std::string ShippedOr(const fs::path& dir, const char* name, const char* type, const json& config) {
  const fs::path p = fs::path(SD_SOURCE_DIR) / "experiments" / "models" / name;
  if (fs::exists(p)) return p.string();
  std::printf("%s: not shipped yet, timing an untrained one\n", name);
  return sd::test::SaveUntrainedCheckpoint(dir, name, type, config);
}

// The shipped BEV configs' sizes: four classes, or road and lane only.
json BevConfig(bool four_classes) {
  json bev = {{"classes", {"road", "lane", "vehicle", "pedestrian"}},
              {"input_width", 224},
              {"input_height", 112},
              {"encoder_channels", {16, 24, 48, 96}},
              {"coarse_channels", 32},
              {"fine_channels", 16},
              {"decoder_channels", {32, 64, 128}},
              {"refine_channels", 12}};
  if (!four_classes) bev["classes"] = {"road", "lane"};
  return bev;
}

// Found or written once per process; the scratch folder is removed at exit.
class ScratchModels {
 public:
  ScratchModels() : dir_(fs::temp_directory_path() / ("sd_env_bench_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    models_.bev_four = ShippedOr(dir_, "bev_four_class.pt", "bev", BevConfig(true));
    models_.bev_static = ShippedOr(dir_, "bev_static.pt", "bev", BevConfig(false));
    models_.route = ShippedOr(dir_, "route.pt", "route", json::object());
    models_.stop = ShippedOr(dir_, "stop.pt", "stop", json::object());
  }
  ~ScratchModels() { fs::remove_all(dir_); }
  const SourceModels& models() const { return models_; }

 private:
  fs::path dir_;
  SourceModels models_;
};

const SourceModels& Models() {
  static const ScratchModels scratch;
  return scratch.models();
}

struct SourceCase {
  const char* name;
  std::map<sd::ChannelKey, sd::SourceKind> sources;
  bool four_class_bev;  // else the static (road + lane) BEV model
};

const std::vector<SourceCase>& SourceCases() {
  using sd::ChannelKey;
  using sd::SourceKind;
  static const std::vector<SourceCase> cases = {
      {"all gt (baseline)", {}, false},
      {"road+lane predicted (static BEV)",
       {{ChannelKey::Road, SourceKind::Predicted}, {ChannelKey::Lane, SourceKind::Predicted}},
       false},
      {"road+lane+vehicles+pedestrians predicted (four-class BEV)",
       {{ChannelKey::Road, SourceKind::Predicted},
        {ChannelKey::Lane, SourceKind::Predicted},
        {ChannelKey::Vehicles, SourceKind::Predicted},
        {ChannelKey::Pedestrians, SourceKind::Predicted}},
       true},
      {"route predicted (GT road/lane input)", {{ChannelKey::Route, SourceKind::Predicted}}, false},
      {"route heatmap", {{ChannelKey::Route, SourceKind::Heatmap}}, false},
      {"stop_zone predicted_binary", {{ChannelKey::StopZone, SourceKind::PredictedBinary}}, false},
  };
  return cases;
}

void BM_PredictedSourcesEnvStep(benchmark::State& state) {
  at::set_num_threads(2);
  const SourceCase& k = SourceCases().at(static_cast<std::size_t>(state.range(0)));
  const SourceModels& m = Models();
  sd::EnvConfig c = sd::test::PredictedSourcesEnvConfig(true);
  for (const auto& [key, src] : k.sources) c.observation.sources[key] = src;
  c.observation.perception.bev_model = k.four_class_bev ? m.bev_four : m.bev_static;
  c.observation.perception.route_model = m.route;
  c.observation.perception.stop_model = m.stop;
  sd::DrivingEnv env(c);
  const sd::Route route = sd::BuildRoute(env.map(), sd::test::kTown01Loop, "r");
  env.Reset(0, route);
  for (int i = 0; i < 3; ++i) env.Step({0.5, 0.0});  // warm-up
  for (auto _ : state) {
    const sd::StepResult r = env.Step({0.5, 0.0});
    if (r.terminated || r.truncated) {  // a finished episode's step costs nothing: start anew
      state.PauseTiming();
      env.Reset(0, route);
      state.ResumeTiming();
    }
  }
  state.SetLabel(k.name);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PredictedSourcesEnvStep)->DenseRange(0, 5)->Iterations(30)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
