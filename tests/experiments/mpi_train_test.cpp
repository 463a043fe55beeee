// DD-PPO `train` (experiments/mpi_train.hpp) under `mpirun -np 2` on the tiny PPO config: the
// ranks keep one policy (the trainer checks the parameter hash equal on every rank after each
// update and exits 3 otherwise), rank 0 alone writes the run folder with the steps of both
// ranks, and one process resumes the two-rank checkpoint. Skips when mpirun or the MPI build
// is missing. A rank killed with kill -9 mid-run ends the job in bounded time with last.pt
// intact, and one process resumes it. (The step-for-step equality with one learner on both rollouts is
// tests/rl/gradient_sync_test.cpp.)
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rl/policy_checkpoint.hpp"
#include "rl/policy_network.hpp"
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

// The params_hash column of train_log.csv at update `update` ("" when no such row).
std::string LoggedHash(const fs::path& csv, long update) {
  std::ifstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    for (std::stringstream r(line); std::getline(r, cell, ',');) row.push_back(cell);
    if (row.size() == header.size() && std::stol(row[0]) == update)
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == "params_hash") return row[i];
  }
  return "";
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

// kill -9 of rank 1 once rank 0 wrote its first checkpoint: Open MPI sends SIGTERM to rank 0
// and SIGKILL 1 s later, so the job ends in bounded time (rank 0 cannot finish an update whose
// all-reduce waits for the dead rank) with a non-zero status; last.pt loads, its parameters
// hash to what train_log.csv logged at its update, and one process resumes from it.
TEST(MpiTrain, KilledRankEndsTheJobWithTheLastCheckpointIntactAndOneProcessResumes) {
  if (const std::string why = MpiMissing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = TempDir("mpi_train_kill");
  const fs::path out = d / "run", last = out / "last.pt";
  const RunResult killed = Shell(
      "(timeout 120 " + MpirunLine(2, "train --quiet --config " + kTiny + " --out " + out.string() + " --updates 40") +
      " & m=$!; n=0; while [ ! -f " + last.string() +
      " ] && [ $n -lt 1200 ]; do sleep 0.05; n=$((n+1)); done; "
      "for p in $(pgrep -P $(pgrep -P $m -x mpirun)); do tr '\\0' '\\n' < "
      "/proc/$p/environ | grep -qx OMPI_COMM_WORLD_RANK=1 && kill -9 $p && echo killed=$p; "
      "done; t=$(date +%s); wait $m; echo status=$? after=$(( $(date +%s) - t ))s)");
  ASSERT_NE(killed.output.find("killed="), std::string::npos) << killed.output;
  EXPECT_EQ(killed.output.find("status=0 "), std::string::npos) << killed.output;
  EXPECT_EQ(killed.output.find("status=124 "), std::string::npos) << killed.output;  // not the 120 s timeout
  const std::size_t after = killed.output.find("after=");
  ASSERT_NE(after, std::string::npos) << killed.output;
  EXPECT_LT(std::stoi(killed.output.substr(after + 6)), 30) << killed.output;

  sd::PolicyCheckpoint ck;
  sd::RoachPolicy policy = sd::LoadPolicyForInference(last.string(), torch::kCPU, &ck);
  const long update = ck.meta.at("counters").at("update").get<long>();
  const long long steps = ck.meta.at("counters").at("env_steps").get<long long>();
  ASSERT_GE(update, 1);
  EXPECT_EQ(steps, 64 * update);  // both ranks' steps
  EXPECT_EQ(sd::ParameterHash(*policy), LoggedHash(out / "train_log.csv", update));

  const RunResult one = Sumodrive("train --config " + kTiny + " --out " + out.string() + " --updates " +
                                  std::to_string(update + 1) + " --resume");
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_NE(one.output.find("resuming " + out.string() + " at update " + std::to_string(update)), std::string::npos)
      << one.output;
  std::vector<std::string> expected;
  for (long u = 1; u <= update; ++u) expected.push_back(std::to_string(64 * u));
  expected.push_back(std::to_string(steps + 32));  // one rank: 16 steps x 2 envs
  EXPECT_EQ(EnvSteps(out / "train_log.csv"), expected);
}

}  // namespace
