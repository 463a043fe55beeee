// The trainings of a study: cells differing only in score axes (or `from:` rows) share one,
// its name and hash; done.json is written and read back, and refused for another config.
#include "experiments/study_training.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

class StudyTrainingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = sd_test::StudyTempDir("training");
    const std::string tiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";
    std::ofstream(dir_ / "s.yaml") << "base: " << tiny << "\naxes: {ppo.seed: [0, 1]}\n"
                                   << "score_axes: {scenario.network: [town01, town02]}\n"
                                   << "agents:\n  - autopilot\n  - {name: expert, train: " << tiny << "}\n"
                                   << "  - {name: swap, from: expert, observation: {stop_zone: gt_binary}}\n";
    study_ = sd::LoadStudyConfig((dir_ / "s.yaml").string());
    cells_ = sd::PrepareStudyCells(study_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  sd::StudyConfig study_;
  std::vector<sd::PreparedCell> cells_;
};

TEST_F(StudyTrainingTest, CellsThatDifferInScoreAxesOnlyShareOneTraining) {
  const sd::StudyTrainingPlan plan = sd::PlanTrainings(study_, cells_);
  ASSERT_EQ(cells_.size(), 12u);
  ASSERT_EQ(plan.trainings.size(), 2u);  // one per ppo.seed, for expert and swap together
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(plan.of_cell[i], -1) << cells_[i].cell.name;  // the autopilot
  for (std::size_t i = 4; i < 12; ++i) {
    const int seed = cells_[i].train_config["ppo"]["seed"].as<int>();
    EXPECT_EQ(plan.of_cell[i], seed) << cells_[i].cell.name;
  }
  EXPECT_EQ(plan.trainings[0].cells, (std::vector<std::size_t>{4, 5, 8, 9}));
  EXPECT_EQ(plan.trainings[0].name.rfind("expert__seed=0__", 0), 0u) << plan.trainings[0].name;
  EXPECT_EQ(plan.trainings[0].name.size(), std::string("expert__seed=0__").size() + 8);
  EXPECT_NE(plan.trainings[0].hash, plan.trainings[1].hash);
  EXPECT_EQ(sd::TrainingDir("/o", plan.trainings[1]), fs::path("/o/trainings") / plan.trainings[1].name);
}

TEST_F(StudyTrainingTest, DoneJsonRoundTripsAndIsIgnoredForAnotherConfig) {
  sd::StudyTrainingPlan plan = sd::PlanTrainings(study_, cells_);
  const sd::StudyTraining& t = plan.trainings[0];
  const fs::path train = sd::TrainingDir(dir_.string(), t) / "train";
  fs::create_directories(train);
  EXPECT_TRUE(sd::ReadTrainingDone(dir_.string(), t).is_null());
  std::ofstream(train / "train_log.csv") << "update,env_steps,episodes\n1,32,2\n2,64,5\n";
  std::ofstream(train / "last.pt") << "x";
  const json done = sd::WriteTrainingDone(dir_.string(), t, 12.5);
  EXPECT_EQ(done["steps"], 64);
  EXPECT_EQ(done["checkpoint"], "train/last.pt");
  EXPECT_EQ(sd::ReadTrainingDone(dir_.string(), t), done);
  const json record = sd::TrainingRecord(t, done);
  EXPECT_EQ(record["path"], "trainings/" + t.name);
  EXPECT_EQ(record["status"], "done");
  EXPECT_EQ(record["config_hash"], t.hash);
  EXPECT_EQ(sd::TrainingRecord(t, json())["status"], "pending");
  sd::StudyTraining other = t;
  other.hash = "0000000000000000";
  EXPECT_TRUE(sd::ReadTrainingDone(dir_.string(), other).is_null());
  fs::remove(train / "last.pt");  // the checkpoint it names is gone
  EXPECT_TRUE(sd::ReadTrainingDone(dir_.string(), t).is_null());
}

}  // namespace
