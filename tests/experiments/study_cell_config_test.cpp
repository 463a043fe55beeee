// The derived cell configs: key paths set, paths made absolute, observation overrides and
// seeds merged, and the training config of a training row.
#include "experiments/study_cell_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;

TEST(StudyCellConfig, SetKeyPathCreatesSectionsAndKeepsSiblings) {
  YAML::Node root = YAML::Load("traffic: {vehicles: 30}\n");
  sd::SetKeyPath(root, "traffic.yellow_scale", YAML::Node(0.5), "s.yaml", "axes.traffic.yellow_scale");
  sd::SetKeyPath(root, "autopilot.perturbation.probability", YAML::Node(0.1), "s.yaml", "axes.x");
  EXPECT_EQ(root["traffic"]["vehicles"].as<int>(), 30);
  EXPECT_DOUBLE_EQ(root["traffic"]["yellow_scale"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(root["autopilot"]["perturbation"]["probability"].as<double>(), 0.1);
}

TEST(StudyCellConfig, SetKeyPathThroughAValueIsAConfigError) {
  YAML::Node root = YAML::Load("seeds: [0, 1]\n");
  try {
    sd::SetKeyPath(root, "seeds.first", YAML::Node(1), "s.yaml", "axes.seeds.first");
    FAIL() << "expected ConfigError";
  } catch (const sd::ConfigError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.key(), "axes.seeds.first");
  }
}

TEST(StudyCellConfig, RelativePathsBecomeAbsoluteTownNamesStay) {
  YAML::Node c = YAML::Load(
      "scenario: {network: ../nets/x.net.xml, routes_file: r.yaml}\nobservation: {models: {stop: m/stop.pt}}\n");
  sd::MakePathsAbsolute(c, "/data/cfg");
  EXPECT_EQ(c["scenario"]["network"].as<std::string>(), "/data/nets/x.net.xml");
  EXPECT_EQ(c["scenario"]["routes_file"].as<std::string>(), "/data/cfg/r.yaml");
  EXPECT_EQ(c["observation"]["models"]["stop"].as<std::string>(), "/data/cfg/m/stop.pt");
  YAML::Node town = YAML::Load("network: town03\n");
  sd::MakePathsAbsolute(town, "/data/cfg");
  EXPECT_EQ(town["network"].as<std::string>(), "town03");
}

class StudyCellConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = sd_test::StudyTempDir("cell"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StudyCellConfigFiles, AgentOverridesSetAndSeedsReachEveryCell) {
  fs::create_directories(dir_ / "cfg");
  std::ofstream(dir_ / "cfg" / "base.yaml") << "scenario:\n  network: town01\n  routes: [town01_test_00]\n"
                                               "observation: {models: {stop: ../models/stop.pt}}\n";
  std::ofstream(dir_ / "cfg" / "train.yaml") << "network: town01\nppo: {total_steps: 1000}\n";
  std::ofstream(dir_ / "study.yaml")
      << "base: cfg/base.yaml\nset: {traffic.signal_mode: scaled}\naxes:\n  traffic.cycle_scale: [1.0, 2.0]\n"
         "agents:\n  - {name: gt, agent: autopilot, observation: {stop_zone: gt_binary}}\n"
         "  - {name: trained, train: cfg/train.yaml}\nseeds: [5]\n";
  const std::vector<sd::PreparedCell> cells =
      sd::PrepareStudyCells(sd::LoadStudyConfig((dir_ / "study.yaml").string()));
  ASSERT_EQ(cells.size(), 4u);
  const YAML::Node& c = cells[1].config;
  EXPECT_EQ(cells[1].cell.name, "gt__cycle_scale=2.0");
  EXPECT_EQ(c["traffic"]["signal_mode"].as<std::string>(), "scaled");
  EXPECT_DOUBLE_EQ(c["traffic"]["cycle_scale"].as<double>(), 2.0);
  EXPECT_EQ(c["observation"]["stop_zone"].as<std::string>(), "gt_binary");
  EXPECT_EQ(c["observation"]["models"]["stop"].as<std::string>(), (dir_ / "models" / "stop.pt").string());
  EXPECT_EQ(c["seeds"].as<std::vector<int>>(), std::vector<int>{5});
  EXPECT_FALSE(cells[1].trains());
  ASSERT_TRUE(cells[3].trains());
  EXPECT_DOUBLE_EQ(cells[3].train_config["traffic"]["cycle_scale"].as<double>(), 2.0);
  EXPECT_EQ(cells[3].train_config["ppo"]["total_steps"].as<int>(), 1000);
  EXPECT_FALSE(cells[3].train_config["seeds"]) << "study seeds are evaluation seeds";
}

}  // namespace

namespace {

TEST_F(StudyCellConfigFiles, SeveralSetKeysEachKeepTheirOwnValue) {
  std::ofstream(dir_ / "base.yaml") << "scenario: {network: town01, routes: [town01_test_00]}\nppo: {n_envs: 2}\n";
  std::ofstream(dir_ / "study.yaml")
      << "base: base.yaml\nset:\n  ppo.total_steps: 32\n  scenario.routes: [town01_test_01]\n"
         "  traffic.yellow_scale: 0.5\n";
  const auto cells = sd::PrepareStudyCells(sd::LoadStudyConfig((dir_ / "study.yaml").string()));
  ASSERT_EQ(cells.size(), 1u);
  const YAML::Node& c = cells[0].config;
  EXPECT_EQ(c["ppo"]["total_steps"].as<int>(), 32) << c;
  EXPECT_EQ(c["scenario"]["routes"].as<std::vector<std::string>>(), std::vector<std::string>{"town01_test_01"}) << c;
  EXPECT_DOUBLE_EQ(c["traffic"]["yellow_scale"].as<double>(), 0.5) << c;
}

}  // namespace

namespace {

// A training row and a `from:` row of it, score_set and score_axes: the scoring configs get
// them, the training configs neither, so both rows derive one training config per ppo.seed.
TEST(StudyCellConfig, ScoreKeysReachTheScoringConfigOnlyAndFromRowsTrainAsTheirRow) {
  const fs::path dir = sd_test::StudyTempDir("cellcfg");
  const std::string tiny = std::string(SD_SOURCE_DIR) + "/tests/rl/data/ppo_tiny.yaml";
  std::ofstream(dir / "s.yaml")
      << "base: " << tiny << "\naxes: {ppo.seed: [0, 1]}\n"
      << "score_set: {traffic.vehicles: 7}\nscore_axes: {scenario.network: [town01, town02]}\n"
      << "agents:\n  - {name: expert, train: " << tiny << "}\n"
      << "  - {name: swap, from: expert, observation: {stop_zone: gt_binary}}\n";
  const std::vector<sd::PreparedCell> cells = sd::PrepareStudyCells(sd::LoadStudyConfig((dir / "s.yaml").string()));
  fs::remove_all(dir);
  ASSERT_EQ(cells.size(), 8u);
  for (const sd::PreparedCell& c : cells) {
    ASSERT_TRUE(c.trains()) << c.cell.name;
    EXPECT_EQ(c.trainer, "expert") << c.cell.name;
    EXPECT_EQ(c.config["traffic"]["vehicles"].as<int>(), 7) << c.cell.name;
    EXPECT_EQ(c.train_config["traffic"]["vehicles"].as<int>(), 5) << c.cell.name;
    EXPECT_EQ(c.train_config["scenario"]["network"].as<std::string>(), "town01") << c.cell.name;
    EXPECT_EQ(c.config["ppo"]["seed"].as<int>(), c.train_config["ppo"]["seed"].as<int>()) << c.cell.name;
    EXPECT_FALSE(c.train_config["seeds"]) << c.cell.name;
    EXPECT_FALSE(c.train_config["observation"]) << c.cell.name;  // the swap's override is scoring only
  }
  EXPECT_EQ(cells[1].config["scenario"]["network"].as<std::string>(), "town02");  // expert__seed=0__network=town02
  EXPECT_EQ(cells[5].config["observation"]["stop_zone"].as<std::string>(), "gt_binary");
}

}  // namespace
