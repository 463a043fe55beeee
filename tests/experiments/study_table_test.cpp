// The paper's table of a study.json: per training seed the episode-weighted mean over the
// towns, then mean ± std over seeds; a seed with a cell not done is left out; the paper's
// numbers beside ours.
#include "experiments/study_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using json = nlohmann::json;

json Cell(const std::string& agent, int seed, const std::string& town, double ds, int episodes,
          const std::string& status = "done") {
  return {{"agent", agent},
          {"point", {{"ppo.seed", seed}, {"scenario.network", town}}},
          {"status", status},
          {"metrics",
           {{"driving_score", ds}, {"route_completion", ds + 0.1}, {"infraction_score", 1.0}, {"episodes", episodes}}}};
}

json Study() {
  json s = {{"agents", {{{"name", "expert"}}, {{"name", "swap"}}}},
            {"table", {{"mean_over", {"scenario.network"}}, {"std_over", {"ppo.seed"}}}},
            {"paper", {{"expert", {{"driving_score", "0.778 ± 0.192"}}}}}};
  s["cells"] = {Cell("expert", 0, "town01", 0.2, 1), Cell("expert", 0, "town02", 0.8, 3),  // seed 0: 0.65
                Cell("expert", 1, "town01", 0.5, 2), Cell("expert", 1, "town02", 0.5, 2),  // seed 1: 0.5
                Cell("swap", 0, "town01", 0.4, 1),   Cell("swap", 0, "town02", 0.9, 1, "running")};
  s["table"]["rows"] = sd::StudyTableRows(s);
  return s;
}

TEST(StudyTable, RowsAreMeansOverSeedsOfEpisodeWeightedTownMeans) {
  const json rows = Study()["table"]["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["agent"], "expert");
  EXPECT_EQ(rows[0]["values"], 2);
  EXPECT_EQ(rows[0]["values_done"], 2);
  EXPECT_NEAR(rows[0]["per_value"][0]["metrics"]["driving_score"].get<double>(), 0.65, 1e-12);
  EXPECT_EQ(rows[0]["per_value"][0]["point"], json({{"ppo.seed", 0}}));
  EXPECT_NEAR(rows[0]["metrics"]["driving_score"]["mean"].get<double>(), 0.575, 1e-12);
  EXPECT_NEAR(rows[0]["metrics"]["driving_score"]["std"].get<double>(), 0.075, 1e-12);
  EXPECT_NEAR(rows[0]["metrics"]["route_completion"]["mean"].get<double>(), 0.675, 1e-12);
  EXPECT_EQ(rows[1]["values_done"], 0);  // its one seed has a cell still running
  EXPECT_TRUE(rows[1]["metrics"].empty());
}

TEST(StudyTable, MarkdownHasOneLinePerRowWithThePapersNumbers) {
  const std::string md = sd::StudyTableMarkdown(Study());
  EXPECT_NE(md.find("| agent | n/N | DS | RC | IS | paper DS | paper RC | paper IS |"), std::string::npos) << md;
  EXPECT_NE(md.find("| expert | 2/2 | 0.575 ± 0.075 | 0.675 ± 0.075 | 1.000 ± 0.000 | 0.778 ± 0.192 | - | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| swap | 0/1 | - | - | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("ppo.seed"), std::string::npos) << md;
  json no_table = Study();
  no_table["table"] = json();
  EXPECT_EQ(sd::StudyTableMarkdown(no_table), "");
}

}  // namespace
