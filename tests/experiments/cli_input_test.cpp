// Bad flags and configs given to the sumodrive program: each exits 2 at once, naming the
// flag (or the file and key). Runs the built program as a subprocess (cli_run.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/experiments/cli_run.hpp"

namespace sd_test {
namespace {

const std::string kSource = SD_SOURCE_DIR;

// A fresh folder of this test run (the pid keeps two runs apart).
fs::path RunDir(const std::string& name) { return TempDir("input_" + name + "_" + std::to_string(getpid())); }

void ExpectRefused(const RunResult& r, const std::string& named) {
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
}

TEST(CliInput, RenderBevRefusesZeroFrames) {
  const fs::path d = RunDir("render_bev");
  ExpectRefused(Sumodrive("render-bev --config " + kSource + "/experiments/configs/smoke.yaml --out " +
                          (d / "out").string() + " --max-frames 0"),
                "--max-frames");
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}

TEST(CliInput, EvalPerceptionRefusesNegativeFrames) {
  const fs::path d = RunDir("eval_perception");
  ExpectRefused(Sumodrive("eval-perception --model bev --data " + d.string() + " --max-frames -5"), "--max-frames");
  fs::remove_all(d);
}

// Runs `batch` on each config; each must exit 2 naming its key and the file.
void ExpectBatchRefuses(const std::string& test, const std::vector<std::pair<std::string, std::string>>& cases) {
  const fs::path d = RunDir(test);
  int k = 0;
  for (const auto& [yaml, key] : cases) {
    const fs::path cfg = Write(d / ("c" + std::to_string(k++) + ".yaml"), yaml);
    const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / "out").string());
    ExpectRefused(r, key);
    // The file named: the config, or for the net's own bound the network.
    const bool net_bound = yaml.find("90000") != std::string::npos;
    EXPECT_NE(r.output.find(net_bound ? "town01.net.xml" : cfg.string()), std::string::npos) << r.output;
  }
  fs::remove_all(d);
}

// Config errors reach the program as exit 2 with the file and key, before any episode.
TEST(CliInput, BatchRefusesHugeOrUnfittingTraffic) {
  ExpectBatchRefuses("traffic", {{"network: town01\ntraffic: {vehicles: 2000000000}\n", "traffic.vehicles"},
                                 {"network: town01\ntraffic: {vehicles: 90000}\n", "traffic.vehicles"}});
}

TEST(CliInput, BatchRefusesSilentlyWrongConfigs) {
  ExpectBatchRefuses("silent", {{"network: town01\nname: ../../x\n", "name"},
                                {"network: town01\nroutes: []\n", "routes"},
                                {"network: town01\nroute_limit: 0\n", "route_limit"}});
}

TEST(CliInput, BatchRefusesDuplicateKeysAndAbsurdNumbers) {
  ExpectBatchRefuses("numbers", {{"network: town01\ntraffic: {vehicles: 3}\ntraffic: {vehicles: 4}\n", "traffic"},
                                 {"network: town01\nbev: {pixels_per_meter: 1e9}\n", "bev.pixels_per_meter"}});
}

TEST(CliInput, BatchRefusesCameraAndWeatherNumbersOutOfRange) {
  ExpectBatchRefuses("cameras",
                     {{"network: town01\ncameras: {draw_distance: .nan}\n", "cameras.draw_distance"},
                      {"network: town01\ncameras: {rig: {front: {pitch_deg: 400}}}\n", "cameras.rig.front.pitch_deg"},
                      {"network: town01\nweather: {speed: .inf}\n", "weather.speed"}});
}

// train-perception's train.* numbers are bounded like the experiment's (here on the shipped
// BEV config with one value changed).
TEST(CliInput, TrainPerceptionRefusesOutOfRangeNumbers) {
  const fs::path d = RunDir("train_perception");
  std::ifstream in(kSource + "/experiments/configs/perception_bev.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string shipped = text.str();
  for (const auto& [from, to, key] : std::vector<std::array<std::string, 3>>{
           {"lr: 3.0e-3", "lr: .nan", "train.lr"}, {"batch_size: 8", "batch_size: 0", "train.batch_size"}}) {
    std::string yaml = shipped;
    ASSERT_NE(yaml.find(from), std::string::npos) << from;
    yaml.replace(yaml.find(from), from.size(), to);
    const fs::path cfg = Write(d / "bev.yaml", yaml);
    ExpectRefused(Sumodrive("train-perception --model bev --config " + cfg.string() + " --data " + d.string() +
                            " --out " + (d / "out").string()),
                  key);
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace sd_test
