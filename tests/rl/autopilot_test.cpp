// The autopilot in ROACH's traffic density on the real stack (SUMO over libtraci, town01):
// it hits no pedestrian, completes the route, and hardly ever stands on a crossing.
#include "rl/autopilot.hpp"

#include <gtest/gtest.h>

#include "core/crossing_overlap.hpp"
#include "core/route_builder.hpp"

namespace sd {
namespace {

EnvConfig DenseTown01() {
  EnvConfig c;
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town01/town01.net.xml";
  c.traffic.backend = "libtraci";  // this test binary may hold the one libsumo elsewhere
  c.traffic.vehicles = 150;
  c.traffic.pedestrians = 200;
  c.monitors = DefaultLeaderboardMonitors();
  return c;
}

struct Drive {
  int standing_on_crossing = 0;  // ticks stopped with the footprint on a crossing
  int pedestrian_collisions = 0;
  EpisodeEnd end = EpisodeEnd::None;
};

Drive DriveOnce(DrivingEnv& env, const Route& route, std::uint64_t seed) {
  Drive d;
  Autopilot ap;
  ap.Reset(seed);
  env.Reset(seed, route);
  for (int i = 0; i < 6000; ++i) {
    const StepResult r = env.Step(ap.Act(env));
    const EgoState& ego = env.world().ego;
    if (ego.speed() < 0.1 && OverlappedCrossing(env.map(), ego.Box()) >= 0) ++d.standing_on_crossing;
    for (const Event& e : r.info.events) d.pedestrian_collisions += e.type == EventType::CollisionPedestrian;
    if (r.terminated || r.truncated) break;
  }
  d.end = env.monitor().end();
  return d;
}

// town01_test_00 (routes.yaml): four signalised junctions with crossings, two right turns.
TEST(Autopilot, AtRoachDensityHitsNoPedestrianAndKeepsOffCrossings) {
  DrivingEnv env(DenseTown01());
  const Route route = BuildRoute(env.map(), {"A0B0", "B0B1", "B1C1", "C1C2", "C2D2", "D2D3"}, "town01_test_00");
  int standing = 0;
  for (std::uint64_t seed : {1, 2}) {
    const Drive d = DriveOnce(env, route, seed);
    standing += d.standing_on_crossing;
    EXPECT_EQ(d.pedestrian_collisions, 0) << "seed " << seed;
    EXPECT_EQ(d.end, EpisodeEnd::Completed) << "seed " << seed;
  }
  // Measured: 3.9 s in all (seed 1: a late yield leaves the front 0.5 m over the entry
  // line); the autopilot before the keep-clear rules waited 20-30 s on crossings here.
  EXPECT_LT(standing, 50) << "ticks stopped on a crossing";
}

}  // namespace
}  // namespace sd
