// Google Benchmark: one DrivingEnv tick (dynamics, SUMO with 60 vehicles and 60 pedestrians,
// monitors, the 15-plane BEV, sensors, reward) on town01, the autopilot driving.
//   build/tests/bench_env
#include <benchmark/benchmark.h>

#include "core/route_builder.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"

namespace {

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

}  // namespace
