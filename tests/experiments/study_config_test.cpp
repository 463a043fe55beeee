// Bad study files: LoadStudyConfig / PrepareStudyCells throw ConfigError naming the study file
// and the key, and `sumodrive study` exits 2 with that message before any cell runs.
#include "experiments/study_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"
#include "core/config_error.hpp"
#include "experiments/study_cell_config.hpp"
#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;

const std::string kSmoke = std::string(SD_SOURCE_DIR) + "/experiments/configs/smoke.yaml";

class StudyConfigTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = sd_test::StudyTempDir("config"); }
  void TearDown() override { fs::remove_all(dir_); }

  // A study file with `body` after a base line; its path.
  std::string Study(const std::string& body) {
    const fs::path f = dir_ / "study.yaml";
    std::ofstream(f) << "base: " << kSmoke << "\n" << body;
    return f.string();
  }
  // The ConfigError of loading and preparing `file` ("" when none).
  static sd::ConfigError ErrorOf(const std::string& file) {
    try {
      sd::PrepareStudyCells(sd::LoadStudyConfig(file));
    } catch (const sd::ConfigError& e) {
      return e;
    }
    return sd::ConfigError("", "", "no error");
  }
  fs::path dir_;
};

TEST_F(StudyConfigTest, AGoodStudyPreparesEveryCell) {
  const auto cells = sd::PrepareStudyCells(
      sd::LoadStudyConfig(Study("axes:\n  traffic.yellow_scale: [1.0, 0.5]\n  traffic.signal_mode: [sumo, actuated]\n"
                                "agents: [autopilot]\nseeds: [3, 4]\n")));
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[1].config["traffic"]["signal_mode"].as<std::string>(), "actuated");
  EXPECT_EQ(cells[1].config["seeds"].as<std::vector<int>>(), (std::vector<int>{3, 4}));
}

TEST_F(StudyConfigTest, ZipGroupsCrossWithTheOtherAxes) {
  const auto cells = sd::PrepareStudyCells(sd::LoadStudyConfig(
      Study("axes:\n  traffic.signal_mode: [scaled, actuated]\n"
            "zip:\n  - {traffic.cycle_scale: [1.0, 2.0, 4.0], traffic.yellow_scale: [0.5, 1.0, 2.0]}\n")));
  ASSERT_EQ(cells.size(), 6u);
  for (const auto& c : cells)
    EXPECT_DOUBLE_EQ(c.config["traffic"]["cycle_scale"].as<double>(),
                     2 * c.config["traffic"]["yellow_scale"].as<double>())
        << c.cell.name;
  EXPECT_EQ(cells[5].cell.name, "autopilot__signal_mode=actuated__cycle_scale=4.0__yellow_scale=2.0");
}

// grids: each its own set, axes, agents and seeds on top of the study's set; cells prefixed.
TEST_F(StudyConfigTest, GridsRunTheirOwnAxesAgentsAndSeedsOnTopOfTheStudysSet) {
  const sd::StudyConfig study =
      sd::LoadStudyConfig(Study("set: {traffic.signal_mode: scaled}\naxes:\n  traffic.yellow_scale: [1.0, 0.5]\n"
                                "agents: [autopilot]\nseeds: [3]\n"
                                "grids:\n  - name: cycle\n    set: {traffic.vehicles: 7}\n"
                                "    axes: {traffic.cycle_scale: [0.5, 2.0], traffic.yellow_scale: [2.0]}\n"
                                "    agents: [{name: slow, agent: autopilot}]\n    seeds: [5]\n"
                                "plots: [{x: traffic.cycle_scale, metric: driving_score}]\n"));
  ASSERT_EQ(study.grids.size(), 2u);
  ASSERT_NE(study.FindAxis("traffic.yellow_scale"), nullptr);
  EXPECT_EQ(study.FindAxis("traffic.yellow_scale")->values.size(), 3u);  // 1.0, 0.5 and the grid's 2.0
  const auto cells = sd::PrepareStudyCells(study);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].cell.name, "autopilot__yellow_scale=1.0");
  EXPECT_EQ(cells[3].cell.name, "cycle__slow__cycle_scale=2.0__yellow_scale=2.0");
  EXPECT_EQ(cells[3].cell.grid, 1u);
  EXPECT_EQ(cells[0].config["seeds"].as<std::vector<int>>(), (std::vector<int>{3}));
  EXPECT_NE(cells[0].config["traffic"]["vehicles"].as<int>(-1), 7);  // the grid's set stays in its grid
  EXPECT_FALSE(cells[0].config["traffic"]["cycle_scale"]);
  const YAML::Node t = cells[3].config["traffic"];
  EXPECT_EQ(t["signal_mode"].as<std::string>(), "scaled");
  EXPECT_EQ(t["vehicles"].as<int>(), 7);
  EXPECT_DOUBLE_EQ(t["cycle_scale"].as<double>(), 2.0);
  EXPECT_EQ(cells[3].config["seeds"].as<std::vector<int>>(), (std::vector<int>{5}));
}

TEST_F(StudyConfigTest, GridsWithoutATopLevelGridHaveOnlyTheirCells) {
  const auto cells = sd::PrepareStudyCells(
      sd::LoadStudyConfig(Study("grids:\n  - {name: a, axes: {traffic.cycle_scale: [1.0, 2.0]}}\n"
                                "  - {name: b, agents: [{name: b_autopilot, agent: autopilot}]}\n")));
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0].cell.name, "a__autopilot__cycle_scale=1.0");
  EXPECT_EQ(cells[2].cell.name, "b__b_autopilot");
}

TEST_F(StudyConfigTest, OneAgentInTwoGridsIsOneAgentWithTheCellsOfBoth) {
  const sd::StudyConfig study = sd::LoadStudyConfig(
      Study("axes: {traffic.yellow_scale: [1.0]}\nagents: [autopilot]\n"
            "grids:\n  - {name: cycle, axes: {traffic.cycle_scale: [0.5, 2.0]}, agents: [autopilot]}\n"));
  ASSERT_EQ(study.agents.size(), 1u);
  const auto cells = sd::ExpandStudy(study);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[2].agent, 0u);
  EXPECT_EQ(cells[2].name, "cycle__autopilot__cycle_scale=2.0");
}

TEST_F(StudyConfigTest, BadGridsNameTheGridAndTheKey) {
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {name: a, axis: {traffic.cycle_scale: [1.0]}}\n")).key(), "grids[0].axis");
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {axes: {traffic.cycle_scale: [1.0]}}\n")).key(), "grids[0].name");
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {name: a, axes: {traffic.cycle_scale: [fast]}}\n")).key(),
            "grids[0].axes.traffic.cycle_scale");
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {name: a, axes: {traffic.cycle_scale: []}}\n")).key(),
            "grids[0].axes.traffic.cycle_scale");
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {name: a, set: {traffic.signal_mode: blinking}}\n")).key(),
            "grids[0].set.traffic.signal_mode");
  const sd::ConfigError twice =
      ErrorOf(Study("agents: [autopilot]\ngrids:\n  - {name: a, agents: [{name: autopilot, agent: ppo:" +
                    std::string(SD_SOURCE_DIR) + "/experiments/models/agent_ppo.pt}]}\n"));
  EXPECT_EQ(twice.key(), "grids[0].agents[0].name");  // one name, two agents
  EXPECT_NE(twice.problem().find("used twice"), std::string::npos) << twice.what();
  EXPECT_EQ(ErrorOf(Study("agents: [autopilot, autopilot]\n")).key(), "agents[1].name");
  EXPECT_EQ(ErrorOf(Study("grids:\n  - {name: a b}\n")).key(), "grids[0].name");
  EXPECT_EQ(ErrorOf(Study("grids: []\n")).key(), "grids");
}

TEST_F(StudyConfigTest, UnknownAxisKeyPathNamesTheFileAndTheAxis) {
  const std::string file = Study("axes:\n  traffic.yelow_scale: [1.0, 0.5]\n");
  const sd::ConfigError e = ErrorOf(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.key(), "axes.traffic.yelow_scale");
  EXPECT_NE(e.problem().find("traffic.yelow_scale"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, AValueOfTheWrongTypeNamesTheAxis) {
  const sd::ConfigError e = ErrorOf(Study("axes:\n  traffic.yellow_scale: [1.0, fast]\n"));
  EXPECT_EQ(e.key(), "axes.traffic.yellow_scale");
  EXPECT_NE(e.problem().find("'fast'"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, AValueTheReaderRejectsNamesTheAxis) {
  const sd::ConfigError e = ErrorOf(Study("axes:\n  traffic.signal_mode: [sumo, blinking]\n"));
  EXPECT_EQ(e.key(), "axes.traffic.signal_mode");
  EXPECT_NE(e.problem().find("blinking"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, AMissingCheckpointNamesTheAgent) {
  const sd::ConfigError e = ErrorOf(Study("agents:\n  - autopilot\n  - {name: x, agent: ppo:no/such.pt}\n"));
  EXPECT_EQ(e.key(), "agents[1].agent");
  EXPECT_NE(e.problem().find("no/such.pt"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, AnEmptyAxisIsRefused) {
  const sd::ConfigError e = ErrorOf(Study("axes:\n  traffic.yellow_scale: []\n"));
  EXPECT_EQ(e.key(), "axes.traffic.yellow_scale");
  EXPECT_NE(e.problem().find("no values"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, ZipGroupsOfUnequalLengthsAreRefused) {
  const sd::ConfigError e =
      ErrorOf(Study("zip:\n  - {traffic.cycle_scale: [1.0, 2.0], traffic.yellow_scale: [1.0, 2.0, 3.0]}\n"));
  EXPECT_EQ(e.key(), "zip[0].traffic.yellow_scale");
  EXPECT_NE(e.problem().find("3 values"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, AnUnknownStudyKeyIsRefused) {
  const sd::ConfigError e = ErrorOf(Study("axis:\n  traffic.yellow_scale: [1.0]\n"));
  EXPECT_EQ(e.key(), "axis");
  EXPECT_NE(e.problem().find("unknown study key"), std::string::npos) << e.what();
}

TEST_F(StudyConfigTest, ABadObservationOverrideNamesTheAgent) {
  const sd::ConfigError e =
      ErrorOf(Study("agents:\n  - {name: a, agent: autopilot, observation: {stop_zone: psychic}}\n"));
  EXPECT_EQ(e.key(), "agents[0].observation");
}

TEST_F(StudyConfigTest, APlotNeedsANumericAxisAndAHeatmapTwoAxes) {
  const sd::ConfigError plot =
      ErrorOf(Study("axes:\n  traffic.signal_mode: [sumo]\n  traffic.yellow_scale: [1.0]\n"
                    "plots: [{x: traffic.signal_mode, metric: x}]\n"));
  EXPECT_EQ(plot.key(), "plots[0].x");
  const sd::ConfigError heat =
      ErrorOf(Study("axes:\n  traffic.signal_mode: [sumo]\n  traffic.yellow_scale: [1.0]\n"
                    "heatmap: {x: traffic.yellow_scale, y: traffic.cycle_scale, metric: x}\n"));
  EXPECT_EQ(heat.key(), "heatmap.y");  // not an axis of the study
}

TEST_F(StudyConfigTest, CommandExitsTwoNamingFileAndKeyBeforeAnythingRuns) {
  const std::string file = Study("axes:\n  traffic.yelow_scale: [1.0, 0.5]\n");
  const fs::path out = dir_ / "out";
  const sd_test::RunResult r = sd_test::Sumodrive("study --config " + file + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("axes.traffic.yelow_scale"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing may run or be written for a bad study";
}

TEST_F(StudyConfigTest, CommandExitsTwoOnAMissingCheckpoint) {
  const std::string file = Study("agents: [ppo:no/such.pt]\n");
  const sd_test::RunResult r = sd_test::Sumodrive("study --config " + file + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("agents[0].agent"), std::string::npos) << r.output;
}

TEST_F(StudyConfigTest, ResumeIntoAFolderOfAnotherStudyExitsTwo) {
  const std::string file = Study("axes:\n  traffic.yellow_scale: [1.0]\n");
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "study.json") << R"({"fingerprint": "0123456789abcdef", "cells": []})";
  const sd_test::RunResult r = sd_test::Sumodrive("study --resume --config " + file + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("made from another study"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "cells")) << r.output;
  // Without --resume an existing study folder is refused too, not overwritten.
  const sd_test::RunResult again = sd_test::Sumodrive("study --config " + file + " --out " + out.string());
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
}

TEST_F(StudyConfigTest, OnlyAnUnknownCellExitsTwo) {
  const std::string file = Study("axes:\n  traffic.yellow_scale: [1.0]\n");
  const sd_test::RunResult r =
      sd_test::Sumodrive("study --only nope --config " + file + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("autopilot__yellow_scale=1.0"), std::string::npos) << r.output;
}

}  // namespace

namespace {

class StudyScoreAxesTest : public StudyConfigTest {
 protected:
  // A study whose training rows train tests/rl/data/ppo_tiny.yaml.
  std::string TrainStudy(const std::string& body) {
    return Study("agents:\n  - {name: expert, train: " + std::string(SD_SOURCE_DIR) +
                 "/tests/rl/data/ppo_tiny.yaml}\n" + body);
  }
};

TEST_F(StudyScoreAxesTest, ScoreAxesAreMarkedAndCrossedWithTheAxes) {
  const sd::StudyConfig s =
      sd::LoadStudyConfig(TrainStudy("axes: {ppo.seed: [0, 1]}\nscore_axes: {scenario.network: [town01, town02]}\n"));
  ASSERT_NE(s.FindAxis("scenario.network"), nullptr);
  EXPECT_TRUE(s.FindAxis("scenario.network")->score_only);
  EXPECT_FALSE(s.FindAxis("ppo.seed")->score_only);
  EXPECT_EQ(sd::PrepareStudyCells(s).size(), 4u);
}

TEST_F(StudyScoreAxesTest, AnAxisAlsoAScoreAxisIsRefused) {
  const sd::ConfigError e = ErrorOf(TrainStudy("axes: {ppo.seed: [0]}\nscore_axes: {ppo.seed: [1]}\n"));
  EXPECT_EQ(e.key(), "score_axes.ppo.seed") << e.what();
  EXPECT_NE(std::string(e.what()).find("an axis twice"), std::string::npos) << e.what();
}

TEST_F(StudyScoreAxesTest, FromMustNameATrainingRow) {
  sd::ConfigError e = ErrorOf(TrainStudy("  - {name: swap, from: nobody}\n"));
  EXPECT_EQ(e.key(), "agents (swap).from") << e.what();
  EXPECT_NE(std::string(e.what()).find("'nobody' is not an agent"), std::string::npos) << e.what();
  e = ErrorOf(TrainStudy("  - autopilot\n  - {name: swap, from: autopilot}\n"));
  EXPECT_NE(std::string(e.what()).find("not a training row"), std::string::npos) << e.what();
  e = ErrorOf(TrainStudy("  - {name: swap, from: expert, agent: autopilot}\n"));
  EXPECT_EQ(e.key(), "agents[1].from") << e.what();
}

TEST_F(StudyScoreAxesTest, TableAndPaperKeysAreChecked) {
  const std::string axes = "axes: {ppo.seed: [0, 1]}\n";
  sd::ConfigError e = ErrorOf(TrainStudy(axes + "table: {rows: agent, std_over: [ppo.sed]}\n"));
  EXPECT_EQ(e.key(), "table.std_over[0]") << e.what();
  e = ErrorOf(TrainStudy(axes + "table: {rows: cell}\n"));
  EXPECT_EQ(e.key(), "table.rows") << e.what();
  e = ErrorOf(TrainStudy(axes + "table: {std_over: [ppo.seed], mean_over: [ppo.seed]}\n"));
  EXPECT_EQ(e.key(), "table.std_over") << e.what();
  e = ErrorOf(TrainStudy(axes + "paper: {expret: {driving_score: 0.7}}\n"));
  EXPECT_EQ(e.key(), "paper.expret") << e.what();
  e = ErrorOf(TrainStudy(axes + "paper: {expert: {ds: 0.7}}\n"));
  EXPECT_EQ(e.key(), "paper.expert.ds") << e.what();
  const sd::StudyConfig s = sd::LoadStudyConfig(
      TrainStudy(axes + "table: {rows: agent, std_over: [ppo.seed]}\npaper: {expert: {driving_score: '< 0.05'}}\n"));
  EXPECT_TRUE(s.table.given);
  EXPECT_EQ(s.table.std_over, std::vector<std::string>{"ppo.seed"});
  EXPECT_EQ(s.paper["expert"]["driving_score"].as<std::string>(), "< 0.05");
}

TEST_F(StudyScoreAxesTest, AScoreSetValueTheReaderRejectsNamesItsKey) {
  const sd::ConfigError e = ErrorOf(TrainStudy("score_set: {traffic.vehicles: many}\n"));
  EXPECT_EQ(e.key(), "score_set.traffic.vehicles") << e.what();
}

TEST_F(StudyScoreAxesTest, ThePaperStudiesLoad) {
  for (const char* name : {"paper.yaml", "paper_smoke.yaml"}) {
    const sd::StudyConfig s = sd::LoadStudyConfig(std::string(SD_SOURCE_DIR) + "/experiments/studies/" + name);
    EXPECT_TRUE(s.table.given) << name;
    EXPECT_FALSE(sd::PrepareStudyCells(s).empty()) << name;
  }
}

}  // namespace
