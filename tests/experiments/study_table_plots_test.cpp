// The table's PNGs: the DS bar chart always (with `table:`), the learning curves from the
// trainings' train_log.csv when a row trains; ReadLearningCurve reads env_steps and the return.
#include "experiments/study_table_plots.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

// Width and height of a PNG file from its IHDR chunk ({0, 0} when it is not a PNG).
std::pair<int, int> PngSize(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (!in || h[0] != 0x89 || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

TEST(StudyTablePlots, BarChartAndLearningCurvesArePngs) {
  const fs::path dir = sd_test::StudyTempDir("tableplots");
  fs::create_directories(dir / "trainings" / "t0" / "train");
  std::ofstream(dir / "trainings" / "t0" / "train" / "train_log.csv")
      << "update,env_steps,episodes,episode_return\n1,32,1,-2.5\n2,64,3,nan\n3,96,4,1.5\n";
  json s = {{"agents", {{{"name", "expert"}, {"train", "/x.yaml"}}, {{"name", "swap"}, {"train", ""}}}},
            {"paper", {{"expert", {{"driving_score", "0.778 ± 0.192"}}}}},
            {"cells",
             {{{"agent", "expert"}, {"training", {{"status", "done"}, {"path", "trainings/t0"}}}},
              {{"agent", "swap"}, {"training", {{"status", "done"}, {"path", "trainings/t0"}}}}}}};
  s["table"] = {{"rows",
                 {{{"agent", "expert"}, {"metrics", {{"driving_score", {{"mean", 0.6}, {"std", 0.1}}}}}},
                  {{"agent", "swap"}, {"metrics", json::object()}}}}};
  const auto curve = sd::ReadLearningCurve((dir / "trainings" / "t0" / "train" / "train_log.csv").string());
  ASSERT_EQ(curve.size(), 2u);  // the nan row is left out
  EXPECT_DOUBLE_EQ(curve[1].first, 96);
  EXPECT_DOUBLE_EQ(curve[1].second, 1.5);
  const std::vector<std::string> names = sd::WriteStudyTablePlots(dir.string(), s);
  EXPECT_EQ(names, (std::vector<std::string>{"table_driving_score.png", "learning_curves.png"}));
  for (const std::string& n : names) {
    const auto [w, h] = PngSize(dir / n);
    EXPECT_GT(w, 300) << n;
    EXPECT_GT(h, 300) << n;
  }
  s["cells"] = json::array();  // no finished training: the bars alone
  fs::remove(dir / "learning_curves.png");
  EXPECT_EQ(sd::WriteStudyTablePlots(dir.string(), s), std::vector<std::string>{"table_driving_score.png"});
  s["table"] = json();
  EXPECT_TRUE(sd::WriteStudyTablePlots(dir.string(), s).empty());
  fs::remove_all(dir);
}

}  // namespace
