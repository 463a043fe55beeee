// study.md's plots: metric means by axis value, numbers or names (programme types), and the
// PNGs the study asks for.
#include "experiments/study_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "temp_folder.hpp"

namespace {
using json = nlohmann::json;

// Two programme types x two yellow scales, one agent; metric m = value given per cell.
json Study() {
  json cells = json::array();
  auto cell = [&](const char* mode, double yellow, double m) {
    cells.push_back({{"agent", "autopilot"},
                     {"point", {{"traffic.signal_mode", mode}, {"traffic.yellow_scale", yellow}}},
                     {"metrics", {{"m", m}}}});
  };
  cell("static", 0.5, 1.0);
  cell("static", 1.0, 2.0);
  cell("actuated", 0.5, 3.0);
  cell("actuated", 1.0, 5.0);
  return {{"axes",
           {{{"key", "traffic.signal_mode"}, {"values", {"static", "actuated"}}},
            {{"key", "traffic.yellow_scale"}, {"values", {1.0, 0.5}}}}},
          {"agents", {{{"name", "autopilot"}}}},
          {"heatmap", {{"x", "traffic.yellow_scale"}, {"y", "traffic.signal_mode"}, {"metric", "m"}}},
          {"plots", {{{"x", "traffic.yellow_scale"}, {"metric", "m"}}}},
          {"cells", cells}};
}

TEST(StudyPlots, MeansByNumericAndNamedAxisValues) {
  const json s = Study();
  EXPECT_DOUBLE_EQ(sd::MeanMetric(s, "autopilot", "m", "traffic.yellow_scale", 0.5), 2.0);
  EXPECT_DOUBLE_EQ(sd::MeanMetric(s, "autopilot", "m", "traffic.signal_mode", json("actuated"), "", json()), 4.0);
  EXPECT_DOUBLE_EQ(
      sd::MeanMetric(s, "autopilot", "m", "traffic.yellow_scale", json(1.0), "traffic.signal_mode", json("static")),
      2.0);
  EXPECT_TRUE(std::isnan(sd::MeanMetric(s, "autopilot", "m", "traffic.signal_mode", json("off"), "", json())));
  EXPECT_TRUE(std::isnan(sd::MeanMetric(s, "expert", "m", "traffic.yellow_scale", 0.5)));
}

TEST(StudyPlots, HeatmapOverAProgrammeAxisAndALinePlotAreWritten) {
  sd_test::TempFolder dir("study_plots");
  const std::vector<std::string> files = sd::WriteStudyPlots(dir.path().string(), Study());
  ASSERT_EQ(files.size(), 2u);
  for (const std::string& f : files) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
    EXPECT_GT(std::filesystem::file_size(dir.path() / f), 1000u) << f;
  }
}

}  // namespace
