// The learner stage of `sumodrive bench` (experiments/bench_learner.hpp), directly and
// through the program (--stages learner, a bad stage name).
#include "experiments/bench_learner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/experiments/cli_run.hpp"

namespace sd {
namespace {
using sd_test::RunResult;
using sd_test::Sumodrive;

TEST(BenchLearner, TimesTheMinibatchesAskedFor) {
  PolicyShape shape;
  shape.height = shape.width = 32;
  PpoConfig ppo;
  ppo.batch_size = 8;
  ppo.threads = 1;
  const LearnerBenchResult r = TimeLearner(shape, ppo, 4);
  EXPECT_EQ(r.minibatches, 4);
  EXPECT_EQ(r.batch, 8);
  EXPECT_EQ(r.threads, 1);
  EXPECT_GT(r.seconds, 0.0);
  EXPECT_NEAR(r.samples_per_second, 4 * 8 / r.seconds, 1e-6 * r.samples_per_second);
  // Epochs are of two minibatches (a rollout of 2 x batch): an odd count rounds up.
  EXPECT_EQ(TimeLearner(shape, ppo, 3).minibatches, 4);
}

TEST(BenchLearner, ProgramReportsTheLearnerStageOnly) {
  const sd_test::fs::path d = sd_test::TempDir("bench_learner");
  const sd_test::fs::path cfg = sd_test::Write(d / "small.yaml",
                                               "scenario: {network: town01, routes: [town01_test_00]}\n"
                                               "bev: {size: 48, pixels_per_meter: 1.25}\n"
                                               "ppo: {batch_size: 16, threads: 1}\n");
  const RunResult r = Sumodrive("bench --config " + cfg.string() + " --stages learner --minibatches 2 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_GT(j["steps_per_second"]["learner"].get<double>(), 0.0);
  EXPECT_FALSE(j["steps_per_second"].contains("privileged_env"));  // not asked for
  EXPECT_EQ(j["learner"]["batch_size"].get<int>(), 16);
  EXPECT_EQ(j["learner"]["minibatches"].get<int>(), 2);
  EXPECT_EQ(j["learner"]["shape"].get<std::string>().rfind("15x48x48 BEV", 0), 0u) << j.dump();
}

TEST(BenchLearner, UnknownStageIsBadInput) {
  const RunResult r = Sumodrive("bench --config " + std::string(SD_SOURCE_DIR) +
                                "/experiments/configs/smoke.yaml --stages privileged_env,learnr");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'learnr' is not a bench stage"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--stages"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sd
