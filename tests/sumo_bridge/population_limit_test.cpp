// The network's population bound: from its lane lengths, refused by key and net.
#include "sumo_bridge/population_limit.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "core/config_error.hpp"
#include "sumo_bridge/sumo_sim.hpp"
#include "sumo_bridge/town_loader.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";

TEST(PopulationLimit, FollowsTheDrivableLaneLength) {
  const RoadMap& map = LoadTown(kTown01)->map;
  const PopulationLimit p = NetPopulationLimit(map);
  double drivable = 0;
  for (const Lane& l : map.lanes) drivable += (l.drivable && !l.internal) ? l.length : 0;
  EXPECT_NEAR(p.drivable_length, drivable, 1e-9);
  EXPECT_EQ(p.vehicles, static_cast<int>(drivable / kVehicleSpacing));
  EXPECT_GT(p.vehicles, 160) << "town01 must hold the training densities (ppo.vehicles up to 160)";
  EXPECT_GE(p.pedestrians, 300);
  EXPECT_NO_THROW(CheckPopulation(map, kTown01, p.vehicles, p.pedestrians));
  try {
    CheckPopulation(map, kTown01, p.vehicles + 1, 0);
    FAIL() << "one vehicle over the bound was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "traffic.vehicles");
    EXPECT_EQ(e.file(), kTown01);
    EXPECT_NE(std::string(e.what()).find(std::to_string(p.vehicles)), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckPopulation(map, kTown01, 0, p.pedestrians + 1), ConfigError);
}

// Refused when the backend is made, before SUMO starts: at once, not after filling memory.
TEST(PopulationLimit, BackendRefusesAHugePopulationAtOnce) {
  TrafficConfig c;
  c.vehicles = 2'000'000'000;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(MakeTrafficSim(kTown01, c), ConfigError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  auto sim = MakeTrafficSim(kTown01, TrafficConfig{});
  EXPECT_THROW(sim->SetPopulation(NetPopulationLimit(sim->map()).vehicles + 1, 0), ConfigError);
}

}  // namespace
}  // namespace sd
