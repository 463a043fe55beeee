// VecEnv (rl/vec_env.hpp) over two `sumodrive ppo-worker`s: StepOrReset steps the envs it is
// not told to reset and resets the others in the same exchange, giving what Step and Reset
// give one after the other; BeginStep / FinishStep of one env while the other is reset give
// what Step gives; the workers' CPU time grows as they step. The workers need the `sumodrive` program built next to the
// tests.
#include "rl/vec_env.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/temp_dir.hpp"

namespace sd {
namespace {

std::vector<std::string> WorkerArgv() {
  const std::filesystem::path dir = sd_test::TestTempDir("vec_env");
  const std::string yaml = (dir / "worker.yaml").string();
  std::ofstream(yaml) << "scenario: {network: town01, routes: train}\n"
                      << "traffic: {vehicles: 5, pedestrians: 5}\n"
                      << "bev: {size: 64, pixels_per_meter: 1.7}\n";
  return {std::string(SD_BINARY_DIR) + "/sumodrive", "ppo-worker", "--config", yaml};
}

TEST(VecEnv, StepOrResetGivesWhatStepAndResetGive) {
  const ObservationShape shape{15, 64, 64, 6};
  const std::size_t bev = std::size_t{15} * 64 * 64;
  const std::vector<EpisodeSpec> first = {{1, 0, 5, 5, -1}, {2, 1, 5, 5, -1}};
  const EpisodeSpec next{7, 1, 5, 5, -1};
  const std::vector<std::array<float, 2>> act = {{{0.5f, 0.1f}}, {{0.4f, -0.1f}}};
  const std::vector<std::string> argv = WorkerArgv();
  VecEnv a(argv, 2, shape), b(argv, 2, shape);
  a.Reset({0, 1}, first);
  b.Reset({0, 1}, first);
  for (int t = 0; t < 3; ++t) {
    a.Step(act);
    b.Step(act);
  }
  // a: env 0 steps while env 1 resets; b: the same as a step of both, then a reset of env 1.
  const std::vector<bool> died = a.StepOrReset(act, {1}, {next});
  EXPECT_FALSE(died[0] || died[1]);
  b.Step(act);
  b.Reset({1}, {next});
  EXPECT_EQ(a.slot(0).tick, 4);
  EXPECT_EQ(a.slot(1).tick, 0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(std::memcmp(a.bev(i), b.bev(i), bev), 0) << "env " << i;
    EXPECT_EQ(a.slot(i).reward, b.slot(i).reward);
  }
  EXPECT_NE(std::memcmp(a.bev(0), a.bev(1), bev), 0);
  a.Step(act);  // the reset env goes on as one reset by Reset
  b.Step(act);
  EXPECT_EQ(std::memcmp(a.bev(1), b.bev(1), bev), 0);
  EXPECT_EQ(a.slot(1).tick, 1);
}

TEST(VecEnv, BeginAndFinishStepOfOneEnvGiveWhatStepGives) {
  const ObservationShape shape{15, 64, 64, 6};
  const std::size_t bev = std::size_t{15} * 64 * 64;
  const std::vector<EpisodeSpec> first = {{1, 0, 5, 5, -1}, {2, 1, 5, 5, -1}};
  const std::vector<std::array<float, 2>> act = {{{0.5f, 0.1f}}, {{0.4f, -0.1f}}};
  const std::vector<std::string> argv = WorkerArgv();
  VecEnv a(argv, 2, shape), b(argv, 2, shape);
  a.Reset({0, 1}, first);
  b.Reset({0, 1}, first);
  const double cpu_before = a.WorkerCpuSeconds();
  for (int t = 0; t < 20; ++t) {
    // a: env 1 starts its step, env 0 steps and finishes in the meantime, then env 1 finishes.
    a.BeginStep({1}, {act[1]});
    a.BeginStep({0}, {act[0]});
    EXPECT_EQ(a.FinishStep({0}), std::vector<bool>{false});
    EXPECT_EQ(a.FinishStep({1}), std::vector<bool>{false});
    b.Step(act);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.slot(i).tick, 20) << "env " << i;
    EXPECT_EQ(std::memcmp(a.bev(i), b.bev(i), bev), 0) << "env " << i;
    EXPECT_EQ(a.slot(i).reward, b.slot(i).reward) << "env " << i;
  }
  // While env 1's step is in flight, env 0 can be reset; env 1's step then still completes.
  a.BeginStep({1}, {act[1]});
  a.Reset({0}, {first[0]});
  EXPECT_EQ(a.FinishStep({1}), std::vector<bool>{false});
  EXPECT_EQ(a.slot(0).tick, 0);
  EXPECT_EQ(a.slot(1).tick, 21);
  EXPECT_GT(a.WorkerCpuSeconds(), cpu_before);  // 40 steps of two envs take CPU
}

}  // namespace
}  // namespace sd
