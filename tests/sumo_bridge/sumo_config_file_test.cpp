// A .sumocfg scenario read (paths, begin) and run as the background by both backends: the
// scenario's own vehicles drive (ids and type read back from SUMO), its additional programme
// runs, the episode starts at its begin time, and our spawner adds nothing.
#include "sumo_bridge/sumo_config_file.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "tests/temp_dir.hpp"
#include "tests/test_networks.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;

TEST(SumoConfigFile, ReadsFilesRelativeToItsFolderAndTheBeginTime) {
  const fs::path d = sd_test::TestTempDir("sumocfg_read");
  const SumoConfigFile c = ReadSumoConfigFile(sd_test::WriteScenario(d).string());
  EXPECT_EQ(c.net_file, fs::weakly_canonical(d / "scn.net.xml").string());
  ASSERT_EQ(c.route_files.size(), 1u);
  EXPECT_EQ(c.route_files[0], fs::weakly_canonical(d / "scn.rou.xml").string());
  ASSERT_EQ(c.additional_files.size(), 1u);
  EXPECT_TRUE(c.has_begin);
  EXPECT_DOUBLE_EQ(c.begin, 100.0);
}

TEST(SumoConfigFile, MissingListedFileOrBadBeginNamesFileAndOption) {
  const fs::path d = sd_test::TestTempDir("sumocfg_bad");
  const fs::path cfg = sd_test::WriteScenario(d);
  sd_test::EditNet(cfg, "scn.rou.xml", "scn.rou.xml,absent.rou.xml");
  try {
    ReadSumoConfigFile(cfg.string());
    ADD_FAILURE() << "a missing route file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), cfg.string());
    EXPECT_EQ(e.key(), "route-files");
    EXPECT_NE(e.problem().find("absent.rou.xml"), std::string::npos) << e.what();
  }
  sd_test::EditNet(cfg, ",absent.rou.xml", "");
  sd_test::EditNet(cfg, "<begin value=\"100\"", "<begin value=\"soon\"");
  try {
    ReadSumoConfigFile(cfg.string());
    ADD_FAILURE() << "a begin of 'soon' was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "begin");
  }
}

struct ScenarioRun {
  int max_population = 0, red = 0, green = 0;
  double sim_seconds = 0;
};

// Replays the ego along ab-bc-cd at 8 m/s for `ticks` on the scenario's background.
ScenarioRun DriveScenario(TrafficSim& sim, int ticks) {
  Route route = BuildRoute(sim.map(), {"ab", "bc", "cd"}, "ego");
  EgoState ego;
  double s = 5;
  auto place = [&] {
    const auto& w = route.waypoints[std::min<std::size_t>(route.waypoints.size() - 1, static_cast<std::size_t>(s))];
    ego.pose = {w.position.x(), w.position.y(), w.yaw};
    ego.vx = 8;
  };
  place();
  sim.Reset(7, route, ego);
  ScenarioRun run;
  WorldState world;
  for (int t = 0; t < ticks; ++t) {
    s += 0.8;
    place();
    sim.SetEgo(ego, s);
    sim.Step();
    sim.Read(world);
    int vehicles = 0, pedestrians = 0;
    sim.Population(&vehicles, &pedestrians);
    run.max_population = std::max(run.max_population, vehicles);
    for (SignalState st : world.stop_lines) {
      run.red += st == SignalState::Red;
      run.green += st == SignalState::Green;
    }
  }
  run.sim_seconds = sim.SimSeconds();
  return run;
}

TrafficConfig ScenarioTraffic(const SumoConfigFile& c, const std::string& backend) {
  TrafficConfig t;
  t.vehicles = t.pedestrians = 0;  // the scenario's demand only
  t.route_files = c.route_files;
  t.additional_files = c.additional_files;
  t.begin = c.begin;
  t.backend = backend;
  return t;
}

class ScenarioBackground : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioBackground, ScenarioVehiclesAndProgrammeRunWithTheEgo) {
  const fs::path d = sd_test::TestTempDir("sumocfg_run_" + GetParam());
  const SumoConfigFile c = ReadSumoConfigFile(sd_test::WriteScenario(d).string());
  auto sim = MakeTrafficSim(c.net_file, ScenarioTraffic(c, GetParam()));
  const ScenarioRun run = DriveScenario(*sim, 150);
  EXPECT_GE(run.max_population, 3);  // a flow vehicle every 3 s; ours would be named sd_v
  EXPECT_EQ(run.red, 0);             // programme "scn": green on every link
  EXPECT_GT(run.green, 0);
  EXPECT_NEAR(run.sim_seconds, 15.0, 1e-6);
  if (GetParam() != "libsumo") return;
  // SUMO read back: the flow's vehicles, of its vType, the additional programme, begin 100 s.
  EXPECT_EQ(libsumo::TrafficLight::getProgram("c"), "scn");
  // SUMO's clock began at 100 s (Reset's own step is before SimSeconds' zero).
  EXPECT_NEAR(libsumo::Simulation::getTime() - run.sim_seconds, 100.0, 0.1 + 1e-6);
  EXPECT_GT(libsumo::Simulation::getTime() - run.sim_seconds, 100.0 - 1e-6);
  int flow = 0;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    EXPECT_TRUE(id == "ego" || id.rfind("scn_flow.", 0) == 0) << id;
    if (id == "ego") continue;
    ++flow;
    EXPECT_EQ(libsumo::Vehicle::getTypeID(id), "bold");
  }
  EXPECT_GE(flow, 3);
}

INSTANTIATE_TEST_SUITE_P(Backends, ScenarioBackground, ::testing::Values("libsumo", "libtraci"));

}  // namespace
}  // namespace sd
