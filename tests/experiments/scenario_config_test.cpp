// The user's own SUMO scenario as the background (experiments/scenario_config.hpp): the keys
// read into the traffic config, bad ones named, and `batch` on a scenario the test writes
// (tests/test_networks.hpp) giving the same summary twice for the same seed, its vehicles'
// own ids and types in the events.
#include "experiments/scenario_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"
#include "tests/test_networks.hpp"

namespace {
namespace fs = std::filesystem;

using sd_test::RunResult;
using sd_test::Sumodrive;
using sd_test::TempDir;
using sd_test::Write;

TEST(ScenarioConfig, SumocfgGivesNetFilesAndBeginAndTurnsOurSpawnerOff) {
  const fs::path d = TempDir("scenario_keys");
  sd_test::WriteScenario(d);
  const sd::ExperimentConfig c = sd::LoadExperimentConfig(
      Write(d / "c.yaml", "scenario:\n  sumocfg: scenario.sumocfg\n  random_routes: {count: 1}\n").string());
  EXPECT_EQ(c.network, fs::weakly_canonical(d / "scn.net.xml").string());
  ASSERT_EQ(c.env.traffic.route_files.size(), 1u);
  EXPECT_EQ(c.env.traffic.route_files[0], fs::weakly_canonical(d / "scn.rou.xml").string());
  ASSERT_EQ(c.env.traffic.additional_files.size(), 1u);
  EXPECT_DOUBLE_EQ(c.env.traffic.begin, 100.0);
  EXPECT_EQ(c.env.traffic.vehicles, 0);
  EXPECT_EQ(c.env.traffic.pedestrians, 0);
}

TEST(ScenarioConfig, ConfigKeysAddFilesOverrideBeginAndAskForOurTraffic) {
  const fs::path d = TempDir("scenario_override");
  sd_test::WriteScenario(d);
  Write(d / "more.rou.xml", "<routes/>\n");
  const sd::ExperimentConfig c = sd::LoadExperimentConfig(
      Write(d / "c.yaml",
            "scenario:\n  sumocfg: scenario.sumocfg\n  begin: 250.5\n  random_routes: {count: 1}\n"
            "traffic: {route_files: [more.rou.xml], vehicles: 5}\n")
          .string());
  ASSERT_EQ(c.env.traffic.route_files.size(), 2u);
  EXPECT_EQ(c.env.traffic.route_files[1], fs::weakly_canonical(d / "more.rou.xml").string());
  EXPECT_DOUBLE_EQ(c.env.traffic.begin, 250.5);
  EXPECT_EQ(c.env.traffic.vehicles, 5);  // asked for: our spawner adds to the scenario's
  EXPECT_EQ(c.env.traffic.pedestrians, 0);
}

TEST(ScenarioConfig, BadScenarioKeysNameTheKey) {
  const fs::path d = TempDir("scenario_bad");
  sd_test::WriteScenario(d);
  const std::pair<const char*, const char*> cases[] = {
      {"scenario: {sumocfg: absent.sumocfg}\n", "scenario.sumocfg"},
      {"scenario: {sumocfg: scenario.sumocfg, begin: -1}\n", "scenario.begin"},
      {"scenario: {sumocfg: scenario.sumocfg, begin: 0.0001}\n", "scenario.begin"},
      {"network: town01\ntraffic: {additional_files: [absent.add.xml]}\n", "traffic.additional_files"},
  };
  for (const auto& [yaml, key] : cases) {
    try {
      sd::LoadExperimentConfig(Write(d / "c.yaml", yaml).string());
      ADD_FAILURE() << yaml;
    } catch (const sd::ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.file(), (d / "c.yaml").string());
    }
  }
}

nlohmann::json Comparable(const fs::path& summary) {
  std::ifstream in(summary);
  nlohmann::json s = nlohmann::json::parse(in);
  s.erase("run");
  for (auto& e : s["episodes"]) e.erase("wall_seconds");
  return s;
}

TEST(ScenarioConfig, BatchOnAScenarioDrivesAndRepeatsWithTheSameSeed) {
  const fs::path d = TempDir("scenario_batch");
  sd_test::WriteScenario(d);
  Write(d / "routes.yaml", "routes:\n  - id: ego_l\n    split: test\n    edges: [ab, bc, cd]\n");
  const fs::path cfg = Write(d / "c.yaml",
                             "scenario:\n  sumocfg: scenario.sumocfg\n  routes_file: routes.yaml\n"
                             "  routes: [ego_l]\nseeds: [3]\n");
  for (const char* out : {"out1", "out2"}) {
    const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / out).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const nlohmann::json a = Comparable(d / "out1" / "summary.json"), b = Comparable(d / "out2" / "summary.json");
  ASSERT_EQ(a["episodes"].size(), 1u);
  EXPECT_EQ(a, b);
  const nlohmann::json& e = a["episodes"][0];
  EXPECT_GT(e["route_completion"].get<double>(), 0.5) << e.dump();
  EXPECT_NEAR(e["sumo_seconds"].get<double>(), e["steps"].get<long>() * 0.1, 1e-6) << e.dump();
}

// Two scenario vehicles of type "bold" inserted where the ego starts (one per lane of ab, SUMO's
// insertion checks off) and held there by a stop: the collision event names the scenario's own
// vehicle and its vType, as SUMO has them.
TEST(ScenarioConfig, CollisionEventNamesTheScenarioVehicleAndItsType) {
  const fs::path d = TempDir("scenario_collision");
  sd_test::WriteScenario(d);
  std::string blockers = "<routes>\n";
  for (const char* lane : {"0", "1"})
    blockers += std::string("  <vehicle id=\"scn_blocker") + lane + "\" type=\"bold\" depart=\"100\" departLane=\"" +
                lane +
                "\" departPos=\"5\" departSpeed=\"0\" insertionChecks=\"none\">\n    <route edges=\"ab bc\"/>\n" +
                "    <stop lane=\"ab_" + lane + "\" endPos=\"6\" duration=\"20\"/>\n  </vehicle>\n";
  Write(d / "blockers.rou.xml", blockers + "</routes>\n");
  Write(d / "routes.yaml", "routes:\n  - id: ego_l\n    split: test\n    edges: [ab, bc, cd]\n");
  const fs::path cfg = Write(d / "c.yaml",
                             "scenario:\n  sumocfg: scenario.sumocfg\n  routes_file: routes.yaml\n"
                             "  routes: [ego_l]\ntraffic: {route_files: [blockers.rou.xml]}\nseeds: [3]\n");
  const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = Comparable(d / "out" / "summary.json");
  int named = 0;
  for (const nlohmann::json& e : s["episodes"][0]["events"]) {
    if (e["type"] != "collision_vehicle") continue;
    EXPECT_EQ(e.value("actor_id", "").rfind("scn_blocker", 0), 0u) << e.dump();
    EXPECT_EQ(e.value("actor_type", ""), "bold") << e.dump();
    ++named;
  }
  EXPECT_GT(named, 0) << s["episodes"][0].dump();
}

}  // namespace
