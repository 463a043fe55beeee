// ExpandAxes / ExpandStudy: the cross product of axis groups, zip groups, cell names.
#include "experiments/study_grid.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/config_error.hpp"

namespace {

sd::StudyAxis Axis(const std::string& key, const std::string& flow_list) {
  sd::StudyAxis a;
  a.key = key;
  a.study_key = "axes." + key;
  for (const YAML::Node& v : YAML::Load(flow_list)) a.values.push_back(v);
  return a;
}

TEST(StudyGrid, CrossProductHasEveryCombinationOnceFirstAxisSlowest) {
  const std::vector<sd::StudyAxisGroup> groups = {{{Axis("traffic.signal_mode", "[sumo, actuated, off]")}, false},
                                                  {{Axis("traffic.yellow_scale", "[1.0, 0.5]")}, false}};
  const std::vector<sd::AxisPoint> points = sd::ExpandAxes(groups);
  ASSERT_EQ(points.size(), 6u);
  std::set<std::string> seen;
  for (const auto& p : points) {
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].first, "traffic.signal_mode");
    EXPECT_EQ(p[1].first, "traffic.yellow_scale");
    seen.insert(p[0].second.Scalar() + "/" + p[1].second.Scalar());
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(points[0][0].second.Scalar(), "sumo");
  EXPECT_EQ(points[1][0].second.Scalar(), "sumo");
  EXPECT_EQ(points[1][1].second.Scalar(), "0.5");
  EXPECT_EQ(points[2][0].second.Scalar(), "actuated");
}

TEST(StudyGrid, ZipGroupValuesGoTogether) {
  const std::vector<sd::StudyAxisGroup> groups = {
      {{Axis("network", "[town01, town03]")}, false},
      {{Axis("traffic.cycle_scale", "[1, 2, 3]"), Axis("traffic.yellow_scale", "[10, 20, 30]")}, true}};
  const std::vector<sd::AxisPoint> points = sd::ExpandAxes(groups);
  ASSERT_EQ(points.size(), 6u);  // 2 x 3, not 2 x 3 x 3
  for (const auto& p : points) {
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(std::stoi(p[2].second.Scalar()), 10 * std::stoi(p[1].second.Scalar())) << p[1].second.Scalar();
  }
}

TEST(StudyGrid, NoAxesIsOnePoint) { EXPECT_EQ(sd::ExpandAxes({}).size(), 1u); }

sd::StudyConfig TwoAgentStudy() {
  sd::StudyConfig s;
  s.file = "study.yaml";
  s.groups = {{{Axis("traffic.yellow_scale", "[0.5, 1.0]")}, false},
              {{Axis("traffic.signal_mode", "[actuated]")}, false}};
  s.agents = {{"autopilot", "autopilot", YAML::Node(), "", ""},
              {"expert pred/stop", "ppo:/x.pt", YAML::Node(), "", ""}};
  return s;
}

TEST(StudyGrid, CellNamesAreReadableAndFolderSafe) {
  const std::vector<sd::StudyCell> cells = sd::ExpandStudy(TwoAgentStudy());
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].name, "autopilot__yellow_scale=0.5__signal_mode=actuated");
  EXPECT_EQ(cells[0].agent, 0u);
  EXPECT_EQ(cells[3].name, "expert_pred_stop__yellow_scale=1.0__signal_mode=actuated");
  EXPECT_EQ(cells[3].agent, 1u);
}

TEST(StudyGrid, AxesSharingALastComponentAreNamedByTheirWholePath) {
  sd::StudyConfig s = TwoAgentStudy();
  s.groups = {{{Axis("traffic.scale", "[1]")}, false}, {{Axis("vehicle.scale", "[2]")}, false}};
  EXPECT_EQ(sd::ExpandStudy(s)[0].name, "autopilot__traffic.scale=1__vehicle.scale=2");
}

TEST(StudyGrid, ValuesThatSanitiseToOneNameAreRefused) {
  sd::StudyConfig s = TwoAgentStudy();
  s.groups = {{{Axis("scenario.routes", "[[a, b], [a/ b]]")}, false}};
  try {
    sd::ExpandStudy(s);
    FAIL() << "expected ConfigError";
  } catch (const sd::ConfigError& e) {
    EXPECT_EQ(e.file(), "study.yaml");
    EXPECT_NE(e.problem().find("both be named"), std::string::npos) << e.what();
  }
}

TEST(StudyGrid, SanitizeNameKeepsOnlyFolderSafeCharacters) {
  EXPECT_EQ(sd::SanitizeName("a b/c:d=1.5-x_y"), "a_b_c_d=1.5-x_y");
}

}  // namespace
