// Traffic-light studies: SUMO's programme as is, scaled, actuated, or lights off.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.hpp"
#include "core/route_builder.hpp"
#include "sumo_bridge/net_reader.hpp"
#include "sumo_bridge/signal_programmes.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";

// Signal state changes over all signalised stop lines during `ticks` ticks, the ego parked.
// `signal_reads` counts the readings of stop lines that the map says are signalised, so a
// test of "lit == 0" can tell lights that are off from lights that were never read.
struct SignalStats {
  long changes = 0, lit = 0, signal_reads = 0;
};

SignalStats Observe(const TrafficConfig& cfg, int ticks) {
  auto sim = MakeTrafficSim(kTown01, cfg);
  const Route route = BuildRoute(sim->map(), {"A0B0", "B0B1"}, "r");
  EgoState ego;
  ego.pose = {route.waypoints[5].position.x(), route.waypoints[5].position.y(), route.waypoints[5].yaw};
  sim->Reset(1, route, ego);
  WorldState world;
  std::vector<SignalState> last;
  SignalStats stats;
  for (int t = 0; t < ticks; ++t) {
    sim->SetEgo(ego, 5);
    sim->Step();
    sim->Read(world);
    EXPECT_EQ(world.stop_lines.size(), sim->map().stop_lines.size());
    for (std::size_t i = 0; i < world.stop_lines.size(); ++i) {
      stats.lit += world.stop_lines[i] != SignalState::None;
      stats.signal_reads += sim->map().stop_lines[i].control == LinkControl::Signal;
      if (!last.empty() && last[i] != world.stop_lines[i]) ++stats.changes;
    }
    last = world.stop_lines;
  }
  return stats;
}

TrafficConfig Quiet() {
  TrafficConfig c;
  c.vehicles = 0;
  c.pedestrians = 0;
  return c;
}

TEST(SignalModes, OffTurnsEveryLightOff) {
  TrafficConfig c = Quiet();
  c.signal_mode = "off";
  const SignalStats s = Observe(c, 50);
  // The signalised stop lines were read on every tick and none was lit...
  EXPECT_GT(s.signal_reads, 50) << "no signalised stop line read: the test would pass vacuously";
  EXPECT_EQ(s.lit, 0);
  // ... while SUMO's own programme lights them over the same ticks.
  const SignalStats on = Observe(Quiet(), 50);
  EXPECT_EQ(on.signal_reads, s.signal_reads);
  EXPECT_GT(on.lit, 0);
}

TEST(SignalModes, ScaledCyclesChangeLessOften) {
  const SignalStats base = Observe(Quiet(), 1500);
  TrafficConfig c = Quiet();
  c.signal_mode = "scaled";
  c.cycle_scale = 2.0;
  const SignalStats slow = Observe(c, 1500);
  EXPECT_GT(base.changes, 0);
  EXPECT_LT(slow.changes, base.changes * 0.8) << base.changes << " vs " << slow.changes;
}

TEST(SignalModes, ActuatedProgrammeIsWrittenAndRuns) {
  const RoadMap map = ReadSumoNet(kTown01);
  TrafficConfig c = Quiet();
  c.signal_mode = "actuated";
  const std::string file = WriteSignalProgrammes(map, c);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("type=\"actuated\""), std::string::npos);
  EXPECT_NE(text.str().find("maxDur"), std::string::npos);
  std::filesystem::remove(file);
  const SignalStats s = Observe(c, 900);
  EXPECT_GT(s.changes, 0);
  EXPECT_GT(s.lit, 0);
}

TEST(SignalModes, UnknownModeIsAConfigError) {
  const RoadMap map = ReadSumoNet(kTown01);
  TrafficConfig c = Quiet();
  c.signal_mode = "disco";
  EXPECT_THROW(WriteSignalProgrammes(map, c), ConfigError);
}

}  // namespace
}  // namespace sd
