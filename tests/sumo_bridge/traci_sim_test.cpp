// The libtraci backend's server: listening on 127.0.0.1 only, and a server that dies
// mid-run reported as such (how it died, its last output, SumoServerDied with the signal),
// not as a socket error.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/route_builder.hpp"
#include "core/runtime_failure.hpp"
#include "sumo_bridge/sumo_args.hpp"
#include "sumo_bridge/sumo_server.hpp"
#include "sumo_bridge/sumo_server_died.hpp"
#include "sumo_bridge/sumo_sim.hpp"

namespace sd {
namespace {

const std::string kTown01 = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";

// SUMO 1.15 itself would bind 0.0.0.0 (tcpip::Socket::accept binds INADDR_ANY).
TEST(TraciSim, ServerListensOnLoopbackOnly) {
  SumoServer server = StartSumoServer(SumoArgs(kTown01, TrafficConfig{}, 0, ""));
  const std::vector<std::string> where = ListeningAddresses(server.port);
  StopSumoServer(server, 0);
  ASSERT_FALSE(where.empty());
  for (const std::string& a : where) EXPECT_EQ(a, "127.0.0.1");
  EXPECT_TRUE(ListeningAddresses(server.port).empty());
}

// The pids of this process's children named sumo.
std::vector<pid_t> SumoChildren() {
  std::vector<pid_t> out;
  std::ifstream children("/proc/self/task/" + std::to_string(getpid()) + "/children");
  for (pid_t pid; children >> pid;) {
    std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
    std::string name;
    comm >> name;
    if (name == "sumo") out.push_back(pid);
  }
  return out;
}

TEST(TraciSim, DeadServerIsReportedWithItsSignal) {
  TrafficConfig c;
  c.backend = "libtraci";
  c.vehicles = 5;
  c.pedestrians = 0;
  auto sim = MakeTrafficSim(kTown01, c);
  const Route route = BuildRoute(sim->map(), {"A0B0", "B0B1"}, "d");
  EgoState ego;
  ego.pose = {route.waypoints[5].position.x(), route.waypoints[5].position.y(), route.waypoints[5].yaw};
  sim->Reset(0, route, ego);
  sim->Step();
  const std::vector<pid_t> servers = SumoChildren();
  ASSERT_EQ(servers.size(), 1u);
  kill(servers[0], SIGKILL);
  try {
    for (int i = 0; i < 10; ++i) sim->Step();
    FAIL() << "stepping a dead server did not fail";
  } catch (const SumoServerDied& e) {  // a RuntimeFailure that carries the signal
    const std::string what = e.what();
    EXPECT_NE(what.find("the SUMO server died (signal 9"), std::string::npos) << what;
    EXPECT_EQ(e.signal(), SIGKILL);
  }
}

}  // namespace
}  // namespace sd
