// The flags of `sumodrive train` that are checked before training starts.
#include "experiments/train_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "temp_folder.hpp"

namespace {

using sd_test::RunResult;
using sd_test::Sumodrive;

const std::string kTiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";

// Negative or zero update counts and time budgets are refused naming the flag and the valid
// range, in a short message. The first run goes without OMP_WAIT_POLICY (CTest gives the other
// tests PASSIVE): train restarts itself to set it, with its flags intact.
TEST(TrainCommand, NonPositiveUpdatesOrTimeBudgetExitTwoNamingTheRange) {
  RunResult r = sd_test::Shell("env -u OMP_WAIT_POLICY " + std::string(SD_BINARY_DIR) + "/sumodrive train --config " +
                               kTiny + " --out /nonexistent/run --updates -5");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--updates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 to 1000000000"), std::string::npos) << r.output;
  for (const char* v : {"-5", "0", "1e300", "nan"}) {
    r = Sumodrive("train --config " + kTiny + " --out /nonexistent/run --time-budget " + v);
    EXPECT_EQ(r.status, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--time-budget"), std::string::npos) << v << ": " << r.output;
    EXPECT_NE(r.output.find("> 0 and at most 3.2e7"), std::string::npos) << v << ": " << r.output;
    EXPECT_LT(r.output.size(), 400u) << r.output;
  }
}

// Stopping on the time budget is a normal end (exit 0) with last.pt written; SIGTERM finishes
// the update, writes last.pt and exits 143 (not 3: neither is a failure).
TEST(TrainCommand, TimeBudgetExitsZeroAndSigtermExits143WithTheCheckpoint) {
  sd_test::TempFolder d("train_stop");
  const std::string budget = (d.path() / "budget").string();
  RunResult r =
      Sumodrive("train --quiet --config " + kTiny + " --out " + budget + " --updates 1000 --time-budget 0.001");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(budget + "/last.pt")) << r.output;

  const std::string run = (d.path() / "term").string();
  r = sd_test::Shell("(" + std::string(SD_BINARY_DIR) + "/sumodrive train --quiet --config " + kTiny + " --out " + run +
                     " --updates 1000 & p=$!; n=0; while [ \"$(cat " + run +
                     "/train_log.csv 2>/dev/null | wc -l)\" -lt 2 ] && [ $n -lt 1200 ]; do sleep 0.05; n=$((n+1)); "
                     "done; kill -TERM $p; wait $p; echo status=$?)");
  EXPECT_NE(r.output.find("status=143"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(run + "/last.pt")) << r.output;
}

// With ppo.towns, worker i drives towns[i mod N], and its own routes are cycled to the
// learner's count (the learner draws route indices below its own town's count).
TEST(TrainCommand, WorkersDriveTheirTownWithTheLearnersRouteCount) {
  sd::ExperimentConfig c;
  c.network = "town01.net.xml";
  EXPECT_EQ(sd::WorkerTownConfig(c, 3).network, "town01.net.xml");  // no towns: the config's net
  c.train_towns = {"a.net.xml", "b.net.xml"};
  EXPECT_EQ(sd::WorkerTownConfig(c, 0).network, "a.net.xml");
  EXPECT_EQ(sd::WorkerTownConfig(c, 1).env.net_file, "b.net.xml");
  EXPECT_EQ(sd::WorkerTownConfig(c, 2).network, "a.net.xml");
  std::vector<sd::Route> own(3);
  for (int k = 0; k < 3; ++k) own[static_cast<std::size_t>(k)].edges = {"e" + std::to_string(k)};
  const std::vector<sd::Route> cycled = sd::CycleRoutes(own, 5);
  ASSERT_EQ(cycled.size(), 5u);
  EXPECT_EQ(cycled[3].edges, own[0].edges);
  EXPECT_EQ(cycled[4].edges, own[1].edges);
  EXPECT_EQ(sd::CycleRoutes(own, 2).size(), 2u);
  EXPECT_TRUE(sd::CycleRoutes({}, 4).empty());
}

// A run whose workers drive two other towns than the learner's trains an update.
TEST(TrainCommand, TrainingTownsOtherThanTheLearnersTrain) {
  sd_test::TempFolder d("train_towns");
  std::ifstream in(kTiny);
  std::stringstream text;
  text << in.rdbuf() << "  towns: [town02, town03]\n";
  const std::filesystem::path cfg = d.path() / "towns.yaml";
  std::ofstream(cfg) << text.str();
  const RunResult r =
      Sumodrive("train --config " + cfg.string() + " --out " + (d.path() / "run").string() + " --updates 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("towns [\"town02\",\"town03\"]"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(d.path() / "run" / "last.pt")) << r.output;
}

}  // namespace
