// The ego's SUMO type turns teleporting off for the ego only: an ego standing at the head of
// its lane past SUMO's --time-to-teleport (120 s) stays where we put it, and the episode ends
// `blocked` at the monitors' limit (180 s).
#include "sumo_bridge/ego_vehicle_type.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/episode_monitor.hpp"
#include "core/route_builder.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";

TEST(EgoVehicleType, FileDeclaresTheBaseTypeWithTeleportingOff) {
  const std::string file = WriteEgoVehicleType("test");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(std::string("id=\"") + kEgoBaseType + "\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("timeToTeleport=\"-1\""), std::string::npos) << text.str();
  std::remove(file.c_str());
}

// SUMO teleports the head vehicle of a lane once it has waited --time-to-teleport (120 s); the
// ego at the head of B1B2 with nothing ahead, held still for the whole blocked limit.
TEST(EgoVehicleType, StandingEgoIsNeverTeleportedAndTheEpisodeEndsBlocked) {
  TrafficConfig c;
  c.vehicles = 6;
  c.pedestrians = 0;
  auto sim = MakeTrafficSim(kTown01, c);
  const Route route = BuildRoute(sim->map(), {"B1B2", "B2C2"}, "stand");
  const RouteWaypoint& w = route.waypoints[60];
  WorldState world;
  world.ego.pose = {w.position.x(), w.position.y(), w.yaw};
  sim->Reset(2, route, world.ego);
  EpisodeMonitor monitor(sim->town(), DefaultLeaderboardMonitors());
  monitor.Reset(route, world);
  const Vec2 front = world.ego.pose.position() + world.ego.pose.forward() * (0.5 * world.ego.length);
  double longest_wait = 0;
  while (!monitor.done() && world.tick < 2000) {
    sim->SetEgo(world.ego, w.s);
    sim->Step();
    ++world.tick;
    sim->Read(world);
    monitor.Update(world);
    for (const std::string& id : libsumo::Simulation::getStartingTeleportIDList())
      ASSERT_NE(id, "ego") << "teleported at t = " << world.time() << " s";
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("ego");
    ASSERT_LT(std::hypot(p.x - front.x(), p.y - front.y()), 0.1) << "t = " << world.time() << " s";
    longest_wait = std::max(longest_wait, libsumo::Vehicle::getWaitingTime("ego"));
  }
  EXPECT_GT(longest_wait, 120.0) << "SUMO never counted the ego as waiting past --time-to-teleport";
  EXPECT_EQ(monitor.end(), EpisodeEnd::Blocked);
  EXPECT_NEAR(world.time(), DefaultLeaderboardMonitors().blocked_time, 0.1 + 1e-9);
}

}  // namespace
}  // namespace sd
