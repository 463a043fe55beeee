// Every signal programme setting changes what SUMO runs: the programme is read back from
// SUMO (libsumo, in this process) after a reset, on town01 and town03.
#include "sumo_bridge/signal_programmes.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "sumo_bridge/net_reader.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

std::string Net(const std::string& town) {
  return std::string(SD_SOURCE_DIR) + "/networks/" + town + "/" + town + ".net.xml";
}

TrafficConfig Quiet() {
  TrafficConfig c;
  c.vehicles = 0;
  c.pedestrians = 0;
  return c;
}

// What SUMO runs for the first light of `town` after a reset with `c`.
struct Running {
  std::string program;
  int type = -1;
  std::vector<std::string> states;
  std::vector<double> durations;
};

Running RunAndRead(const std::string& town, const TrafficConfig& c, std::unique_ptr<TrafficSim>* keep = nullptr) {
  auto sim = MakeTrafficSim(Net(town), c);
  const Lane& lane = *std::find_if(sim->map().lanes.begin(), sim->map().lanes.end(),
                                   [](const Lane& l) { return l.drivable && !l.internal; });
  const Route route = BuildRoute(sim->map(), {sim->map().edges[lane.edge].id}, "r");
  EgoState ego;
  ego.pose = {route.waypoints[2].position.x(), route.waypoints[2].position.y(), route.waypoints[2].yaw};
  sim->Reset(1, route, ego);
  Running r;
  const std::string id = sim->map().traffic_lights.front().id;
  r.program = libsumo::TrafficLight::getProgram(id);
  for (const libsumo::TraCILogic& logic : libsumo::TrafficLight::getAllProgramLogics(id)) {
    if (logic.programID != r.program) continue;
    r.type = logic.type;
    for (const auto& ph : logic.phases) r.states.push_back(ph->state), r.durations.push_back(ph->duration);
  }
  if (keep) *keep = std::move(sim);
  return r;
}

bool AnyStateHas(const Running& r, char c) {
  return std::any_of(r.states.begin(), r.states.end(), [c](const std::string& s) { return s.find(c) != s.npos; });
}

class SignalProgrammes : public ::testing::TestWithParam<const char*> {};

TEST_P(SignalProgrammes, NetProgrammeRunsUnchangedByDefault) {
  const RoadMap map = ReadSumoNet(Net(GetParam()));
  const Running r = RunAndRead(GetParam(), Quiet());
  EXPECT_EQ(r.program, map.traffic_lights.front().program_id);
  EXPECT_EQ(r.states.size(), map.traffic_lights.front().phases.size());
  EXPECT_FALSE(RewritesSignals(Quiet()));
}

TEST_P(SignalProgrammes, EachTypeIsWhatSumoRuns) {
  // SUMO 1.15 reports delay_based as 5, its own enum value (TraCIConstants.h says 4).
  for (const auto& [mode, type] : {std::pair<const char*, int>{"static", libsumo::TRAFFICLIGHT_TYPE_STATIC},
                                   {"actuated", libsumo::TRAFFICLIGHT_TYPE_ACTUATED},
                                   {"delay_based", 5}}) {
    TrafficConfig c = Quiet();
    c.signal_mode = mode;
    const Running r = RunAndRead(GetParam(), c);
    EXPECT_EQ(r.program, std::string("sd_") + mode);
    EXPECT_EQ(r.type, type) << mode;
  }
  TrafficConfig off = Quiet();
  off.signal_mode = "off";
  EXPECT_EQ(RunAndRead(GetParam(), off).program, "off");
}

TEST_P(SignalProgrammes, TimingScalesTheNetsDurations) {
  const Running base = RunAndRead(GetParam(), Quiet());
  TrafficConfig c = Quiet();
  c.cycle_scale = 2.0;
  c.yellow_scale = 0.5;
  const Running r = RunAndRead(GetParam(), c);
  ASSERT_EQ(r.states.size(), base.states.size());
  for (std::size_t k = 0; k < r.states.size(); ++k) {
    const bool yellow = r.states[k].find_first_of("yY") != std::string::npos;
    EXPECT_DOUBLE_EQ(r.durations[k], std::max(1.0, base.durations[k] * (yellow ? 0.5 : 2.0))) << k;
  }
}

TEST_P(SignalProgrammes, AllRedFollowsEveryYellow) {
  TrafficConfig c = Quiet();
  c.all_red = 2.0;
  const Running r = RunAndRead(GetParam(), c);
  int yellows = 0;
  for (std::size_t k = 0; k < r.states.size(); ++k) {
    if (r.states[k].find_first_of("yY") == std::string::npos) continue;
    ++yellows;
    ASSERT_LT(k + 1, r.states.size());
    const std::string& next = r.states[k + 1];
    EXPECT_DOUBLE_EQ(r.durations[k + 1], 2.0);
    for (std::size_t i = 0; i < next.size(); ++i)
      if (r.states[k][i] == 'y' || r.states[k][i] == 'Y') {
        EXPECT_EQ(next[i], 'r') << k << " link " << i;
      }
  }
  EXPECT_GT(yellows, 0);
}

TEST_P(SignalProgrammes, EuConventionShowsRedYellowBeforeGreen) {
  EXPECT_FALSE(AnyStateHas(RunAndRead(GetParam(), Quiet()), 'u'));
  TrafficConfig c = Quiet();
  c.signal_convention = "eu";
  const Running r = RunAndRead(GetParam(), c);
  ASSERT_TRUE(AnyStateHas(r, 'u'));
  for (std::size_t k = 0; k < r.states.size(); ++k) {
    const std::string& next = r.states[(k + 1) % r.states.size()];
    for (std::size_t i = 0; i < next.size(); ++i)
      if (r.states[k][i] == 'u') {
        EXPECT_TRUE(next[i] == 'G' || next[i] == 'g') << k << " link " << i;
      }
  }
}

TEST_P(SignalProgrammes, UsConventionLetsRightTurnsGoOnRed) {
  TrafficConfig c = Quiet();
  c.signal_convention = "us";
  const RoadMap map = ReadSumoNet(Net(GetParam()));
  bool right_turn_at_red = false;  // somewhere in the town a right turn shows red in the net
  for (std::size_t tls = 0; tls < map.traffic_lights.size(); ++tls) {
    const std::vector<SignalPhase> us = RewritePhases(map, static_cast<int>(tls), c);
    const std::vector<SignalPhase>& net = map.traffic_lights[tls].phases;
    ASSERT_EQ(us.size(), net.size());
    for (std::size_t k = 0; k < net.size(); ++k)
      for (std::size_t i = 0; i < net[k].state.size(); ++i) {
        if (us[k].state[i] == net[k].state[i]) continue;
        EXPECT_TRUE(net[k].state[i] == 'r' && us[k].state[i] == 's') << tls << " " << k << " " << i;
        right_turn_at_red = true;
      }
  }
  EXPECT_TRUE(right_turn_at_red);
  // What SUMO runs has the rewritten states: as many 's' as RewritePhases made for the first light.
  std::size_t expected = 0, running = 0;
  for (const SignalPhase& p : RewritePhases(map, 0, c)) expected += std::count(p.state.begin(), p.state.end(), 's');
  for (const std::string& s : RunAndRead(GetParam(), c).states) running += std::count(s.begin(), s.end(), 's');
  EXPECT_EQ(running, expected);
}

TEST_P(SignalProgrammes, RedLightRunnersAreSpawnedWithTheirType) {
  TrafficConfig c = Quiet();
  c.vehicles = 40;
  c.red_light_runners = 0.5;
  c.red_runner_time = 4.0;
  std::unique_ptr<TrafficSim> sim;
  RunAndRead(GetParam(), c, &sim);
  int runners = 0, others = 0;
  for (const std::string& v : libsumo::Vehicle::getIDList()) {
    if (v == "ego") continue;
    (libsumo::Vehicle::getTypeID(v) == kRedRunnerType ? runners : others)++;
  }
  EXPECT_GT(runners, 5);
  EXPECT_GT(others, 5);
  // libsumo does not read junction-model parameters back: check the type SUMO was given.
  const std::string file = WriteSignalProgrammes(sim->map(), c, "runner_test");
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(std::string("<vType id=\"") + kRedRunnerType + "\" jmDriveAfterRedTime=\"4\"/>"), text.npos);
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Towns, SignalProgrammes, ::testing::Values("town01", "town03"));

TEST(SignalProgrammesConfig, UnknownModeOrConventionIsAConfigError) {
  TrafficConfig c = Quiet();
  c.signal_convention = "mars";
  EXPECT_THROW(RewritesSignals(c), ConfigError);
  c = Quiet();
  c.signal_mode = "disco";
  EXPECT_THROW(RewritesSignals(c), ConfigError);
}

}  // namespace
}  // namespace sd
