// DD-PPO `train` (experiments/mpi_train.hpp) under `mpirun -np 2` on the tiny PPO config: the
// ranks keep one policy (the trainer checks the parameter hash equal on every rank after each
// update and exits 3 otherwise), rank 0 alone writes the run folder with the steps of both
// ranks, and one process resumes the two-rank checkpoint. Skips when mpirun or the MPI build
// is missing. (The step-for-step equality with one learner on both rollouts is
// tests/rl/gradient_sync_test.cpp.)
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/experiments/mpi_run.hpp"

namespace {
using namespace sd_test;

const std::string kTiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";

// The env_steps column of train_log.csv (the 2nd), one entry per update.
std::vector<std::string> EnvSteps(const fs::path& csv) {
  std::vector<std::string> steps;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::size_t a = line.find(',');
    steps.push_back(line.substr(a + 1, line.find(',', a + 1) - a - 1));
  }
  return steps;
}

TEST(MpiTrain, TwoRanksTrainOnePolicyAndOneProcessResumesTheirCheckpoint) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_train");
  const std::string out = (d / "run").string();
  const RunResult two = Mpirun(2, "train --config " + kTiny + " --out " + out + " --updates 3");
  ASSERT_EQ(two.status, 0) << two.output;  // 3 (and the hashes of both ranks) on a divergence
  EXPECT_NE(two.output.find("DD-PPO over 2 ranks x 2 env workers, rank seeds [3,"), std::string::npos) << two.output;
  // 3 updates x 2 epochs x 2 minibatches (32 samples a rank, batch 16): one gradient reduce each.
  EXPECT_NE(two.output.find("12 gradient all-reduces"), std::string::npos) << two.output;
  // Each update counts both ranks' rollouts: 16 steps x 2 envs x 2 ranks.
  EXPECT_EQ(EnvSteps(d / "run" / "train_log.csv"), (std::vector<std::string>{"64", "128", "192"}));
  EXPECT_TRUE(fs::exists(d / "run" / "last.pt"));
  const RunResult one = Sumodrive("train --quiet --config " + kTiny + " --out " + out + " --updates 4 --resume");
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(EnvSteps(d / "run" / "train_log.csv"), (std::vector<std::string>{"64", "128", "192", "224"}));
}

}  // namespace
