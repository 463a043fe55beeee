// study.json / study.md: a cell's numbers come from its summary.json `aggregate`, whatever keys
// it has (a metric added later shows up without a change here); completeness of a summary.
#include "experiments/study_report.hpp"

#include <gtest/gtest.h>

#include "experiments/study_grid.hpp"

namespace {
using json = nlohmann::json;

TEST(StudyReport, MetricsAreEveryNumberOfTheAggregate) {
  const json summary = json::parse(R"({"aggregate": {
      "driving_score": {"mean": 0.8, "std": 0.1}, "route_completion": {"mean": 0.9, "std": 0.0},
      "red_light_runs_per_km": {"mean": 0.25, "std": 0.05}, "infractions": {"red_light": 3},
      "episodes": 4, "note": "text is not a metric"}})");
  sd::CellState st;
  sd::ReadCellMetrics(summary, st);
  EXPECT_DOUBLE_EQ(st.metrics["driving_score"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(st.metrics_std["driving_score"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(st.metrics["red_light_runs_per_km"].get<double>(), 0.25);
  EXPECT_EQ(st.metrics["infractions.red_light"].get<int>(), 3);
  EXPECT_EQ(st.metrics["episodes"].get<int>(), 4);
  EXPECT_FALSE(st.metrics.contains("note"));
  EXPECT_FALSE(st.metrics_std.contains("episodes"));
}

TEST(StudyReport, SummaryIsCompleteOnlyWithEveryPlannedEpisode) {
  json s = json::parse(R"({"planned_episodes": 2, "episodes": [{}], "aggregate": {}})");
  EXPECT_FALSE(sd::SummaryComplete(s));
  s["episodes"].push_back(json::object());
  EXPECT_TRUE(sd::SummaryComplete(s));
  s.erase("aggregate");
  EXPECT_FALSE(sd::SummaryComplete(s));
  EXPECT_FALSE(sd::SummaryComplete(json()));
}

TEST(StudyReport, MarkdownHasOneTablePerAgentWithTheNewMetricColumn) {
  sd::StudyConfig study;
  study.file = "s.yaml";
  study.name = "s";
  sd::StudyAxis axis{"traffic.yellow_scale", {YAML::Load("1.0"), YAML::Load("0.5")}, "axes.traffic.yellow_scale"};
  study.groups = {{{axis}, false}};
  study.agents = {{"autopilot", "autopilot", YAML::Node(), "", ""}, {"expert", "ppo:/e.pt", YAML::Node(), "", ""}};
  std::vector<sd::PreparedCell> cells;
  for (const sd::StudyCell& c : sd::ExpandStudy(study)) cells.push_back({c, YAML::Node(), YAML::Node(), ""});
  std::vector<sd::CellState> states(cells.size());
  sd::ReadCellMetrics(json::parse(R"({"aggregate": {"driving_score": {"mean": 0.5, "std": 0.25},
                                      "stop_overshoot_m": {"mean": 1.5, "std": 0}}})"),
                      states[2]);
  states[2].status = sd::CellStatus::kDone;
  const json sj = sd::StudyJson(study, cells, states, "abc", json::object());
  EXPECT_EQ(sj["cells"].size(), 4u);
  EXPECT_EQ(sj["cells"][2]["status"], "done");
  EXPECT_EQ(sj["cells"][0]["status"], "pending");
  EXPECT_EQ(sj["progress"]["done"], 1);
  const std::string md = sd::StudyMarkdown(sj, {"heatmap_expert.png"});
  EXPECT_NE(md.find("## autopilot"), std::string::npos) << md;
  EXPECT_NE(md.find("## expert"), std::string::npos) << md;
  EXPECT_NE(md.find("stop_overshoot_m"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.500 ± 0.000 | done |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.0 | 0.500 ± 0.250 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![heatmap_expert.png](heatmap_expert.png)"), std::string::npos) << md;
}

// With grids, an agent's table has the axes its own grid varies, and says which grid it is.
TEST(StudyReport, AGridAgentsTableHasItsOwnAxes) {
  sd::StudyConfig study;
  study.file = "s.yaml";
  study.name = "s";
  sd::StudyAxis yellow{"traffic.yellow_scale", {YAML::Load("1.0"), YAML::Load("0.5")}, "axes.traffic.yellow_scale"};
  sd::StudyAxis lights{"cameras.lights", {YAML::Load("near_side"), YAML::Load("far_side")}, "grids[0].axes.x"};
  study.agents = {{"autopilot", "autopilot", YAML::Node(), "", ""}, {"cam", "autopilot", YAML::Node(), "", ""}};
  study.grids = {{"", {}, {}, {{{yellow}, false}}, {0}, {}, ""},
                 {"cameras", {}, {}, {{{lights}, false}}, {1}, {}, "grids[0]."}};
  study.groups = {{{yellow}, false}, {{lights}, false}};
  std::vector<sd::PreparedCell> cells;
  for (const sd::StudyCell& c : sd::ExpandStudy(study)) cells.push_back({c, YAML::Node(), YAML::Node(), ""});
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[2].cell.name, "cameras__cam__lights=near_side");
  const json sj = sd::StudyJson(study, cells, std::vector<sd::CellState>(cells.size()), "abc", json::object());
  EXPECT_EQ(sj["agents"][1]["grid"], "cameras");
  const std::string md = sd::StudyMarkdown(sj, {});
  const std::size_t cam = md.find("## cam (grid cameras)");
  ASSERT_NE(cam, std::string::npos) << md;
  const std::string cam_table = md.substr(cam), top_table = md.substr(0, cam);
  EXPECT_NE(cam_table.find("| cameras.lights | driving_score"), std::string::npos) << md;
  EXPECT_EQ(cam_table.find("traffic.yellow_scale"), std::string::npos) << md;
  EXPECT_NE(top_table.find("| traffic.yellow_scale | driving_score"), std::string::npos) << md;
  EXPECT_EQ(top_table.find("cameras.lights"), std::string::npos) << md;
}

}  // namespace
