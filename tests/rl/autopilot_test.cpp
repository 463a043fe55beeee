// The autopilot on the real stack (SUMO, town01 and town02): in ROACH's traffic density it
// hits no pedestrian, completes the route and hardly ever stands on a crossing; it goes on
// through a junction's exit when a car turns in behind it; it waits at red lights and runs
// none, halts at all-way stops, and its perturbation is seeded. Each test builds its own env.
#include "rl/autopilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>

#include "core/crossing_overlap.hpp"
#include "core/route_builder.hpp"
#include "tests/rl/scripted_car.hpp"
#include "tests/rl/town01_env.hpp"

namespace sd {
namespace {

EnvConfig DenseTown01() {
  EnvConfig c;
  c.net_file = test::kTown01Net;
  c.traffic.backend = "libtraci";  // a sumo server process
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
  // Seed 1 only (235 s of driving; seed 2, 322 s, drove the same way: no hit, completed, 0.2 s
  // on a crossing). Measured: 0 ticks on a crossing (once 3.9 s, a late yield leaving the front
  // 0.5 m over the entry line); the autopilot before the keep-clear rules waited 20-30 s on
  // crossings here.
  const Drive d = DriveOnce(env, route, 1);
  EXPECT_EQ(d.pedestrian_collisions, 0);
  EXPECT_EQ(d.end, EpisodeEnd::Completed);
  EXPECT_LT(d.standing_on_crossing, 50) << "ticks stopped on a crossing";
}

// town01_test_02 with seed 1: a pedestrian stands on the corner of its second right turn,
// 1.0 m beside the rounded path (1.2 m beside the lane's centre). Held at the line for it,
// the autopilot stood through every green until the episode ended blocked at 281 s; moving
// its line back towards the centre it passes.
TEST(Autopilot, PassesAPedestrianStandingOnTheCornerOfARoundedRightTurn) {
  EnvConfig c = DenseTown01();
  c.traffic.backend = "libsumo";
  DrivingEnv env(c);
  const Route route = BuildRoute(env.map(), {"D2D3", "D3C3", "C3C2", "C2B2", "B2A2", "A2A3"}, "town01_test_02");
  const Drive d = DriveOnce(env, route, 1);
  EXPECT_EQ(d.end, EpisodeEnd::Completed);
  EXPECT_EQ(d.pedestrian_collisions, 0);
}

// town03_test_01 with seed 1: at its first right turn a pedestrian walks along the kerb of the
// exit towards the corner the ego passes 0.7 m from. Watched only once within a metre or
// 3.5 m of the crossing, it reached the ego's side after the ego had slowed for the bend, and
// walked into it as it stood on the crossing (at 19 s).
TEST(Autopilot, YieldsToAPedestrianWalkingAlongTheKerbIntoItsTurn) {
  EnvConfig c = DenseTown01();
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town03/town03.net.xml";
  c.traffic.backend = "libsumo";
  DrivingEnv env(c);
  const Route route = BuildRoute(env.map(), {"D2D3", "D3E3", "E3E2", "E2D2"}, "town03_test_01");
  const Drive d = DriveOnce(env, route, 1);
  EXPECT_EQ(d.pedestrian_collisions, 0);
  EXPECT_EQ(d.end, EpisodeEnd::Completed);
}

// town02_test_00 seed 1 at 196.5 s, scripted (SUMO's town02, no other traffic): once the
// ego's front is 4.8 m before the end of its left turn from B2C2 into C2C3, a car 4.4 m
// before the end of D2C2 at 10.9 m/s turns right into the same exit lane, braking at
// 4.5 m/s^2 to 4.5 m/s for the turn, blind to the ego inside the junction; it follows the ego
// once the ego is wholly on C2C3. Before, the ego yielded to it 2.7 m before its exit and stood
// there, its rear in the car's way, and SUMO's car drove into it.
TEST(Autopilot, GoesOnThroughItsExitWhenACarTurnsInBehindIt) {
  EnvConfig c = DenseTown01();
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town02/town02.net.xml";
  c.traffic.backend = "libsumo";
  c.traffic.vehicles = c.traffic.pedestrians = 0;
  auto owned =
      std::make_unique<test::ScriptedCar>(c, test::ScriptedCarSpec{.lanes = {"D2C2_1", ":C2_0_0", ":C2_12_0", "C2C3_1"},
                                                                   .before_end = 4.4,
                                                                   .speed = 10.9,
                                                                   .decel = 4.5,
                                                                   .turn_speed = 4.5,
                                                                   .ego_lane = "C2C3_1",
                                                                   .trigger = 4.8,
                                                                   .follows = true});
  const test::ScriptedCar& car = *owned;
  DrivingEnv env(c, std::move(owned));
  const Route route = BuildRoute(env.map(), {"B2C2", "C2C3"}, "town02_test_00's end");
  Autopilot ap;
  ap.Reset(1);
  env.Reset(1, route, 60.0);
  int collisions = 0;
  double slowest = std::numeric_limits<double>::infinity();  // m/s in the junction with the car there
  for (int i = 0; i < 600 && env.monitor().progress().s < car.mark_s() + 20.0; ++i) {
    const StepResult r = env.Step(ap.Act(env));
    for (const Event& e : r.info.events) collisions += e.type == EventType::CollisionVehicle;
    const double front = env.monitor().progress().s + 0.5 * env.world().ego.length;
    if (car.on_the_road() && front < car.mark_s()) slowest = std::min(slowest, env.world().ego.speed());
    if (r.terminated || r.truncated) break;
  }
  ASSERT_TRUE(car.on_the_road()) << "the ego never came near its exit";
  EXPECT_EQ(collisions, 0);
  EXPECT_GT(slowest, 1.0) << "the ego halted in its exit with the car turning in behind it";
}

TEST(Autopilot, StopsAtRedLightsAndRunsNone) {
  DrivingEnv env(test::Town01Config());
  const Route route = BuildRoute(env.map(), test::kTown01Loop, "r");
  int stopped_at_red = 0;
  for (std::uint64_t seed : {0, 1, 2}) {
    Autopilot ap;
    ap.Reset(seed);
    env.Reset(seed, route);
    for (int i = 0; i < 3000; ++i) {
      const StepResult r = env.Step(ap.Act(env));
      for (const Event& e : r.info.events) EXPECT_NE(e.type, EventType::RedLight) << "seed " << seed;
      double d = 0;
      const int light = env.monitor().next_signal(&d);
      if (light >= 0 && d >= 0 && d < 4 && env.world().stop_lines[light] == SignalState::Red &&
          env.world().ego.speed() < 0.1)
        ++stopped_at_red;
      if (r.terminated || r.truncated) break;
    }
  }
  EXPECT_GT(stopped_at_red, 0) << "the autopilot never waited at a red light on this route";
}

TEST(Autopilot, PerturbationIsSeededAndChangesActions) {
  DrivingEnv env(test::Town01Config());
  const Route route = BuildRoute(env.map(), test::kTown01Loop, "r");
  AutopilotConfig cfg;
  cfg.perturbation.enabled = true;
  cfg.perturbation.probability = 0.2;
  cfg.perturbation.cooldown = 0.5;
  auto actions = [&](const AutopilotConfig& c, std::uint64_t seed) {
    Autopilot ap(c);
    ap.Reset(seed);
    env.Reset(9, route);
    std::vector<double> out;
    for (int i = 0; i < 100; ++i) {
      const auto a = ap.Act(env);
      out.push_back(a[1]);
      env.Step(a);
    }
    return out;
  };
  const auto p1 = actions(cfg, 1), p2 = actions(cfg, 1), plain = actions(AutopilotConfig{}, 1);
  EXPECT_EQ(p1, p2);
  EXPECT_NE(p1, plain);
}

TEST(Autopilot, HaltsAtAllWayStopsAndCommitsNoStopSignInfraction) {
  EnvConfig c;
  c.net_file = std::string(SD_SOURCE_DIR) + "/networks/town02/town02.net.xml";
  c.traffic.backend = "libtraci";  // a sumo server process, as the dense-traffic test above
  c.traffic.vehicles = 10;
  c.traffic.pedestrians = 10;
  c.monitors = DefaultLeaderboardMonitors();
  DrivingEnv env(c);
  const Route route = BuildRoute(env.map(), {"B4B5", "B5C5", "C5C4", "C4D4"}, "stops");
  int signs = 0;
  for (const RouteStop& s : route.stops) signs += env.map().stop_lines[s.stop_line].control == LinkControl::AllWayStop;
  ASSERT_GE(signs, 1) << "the route should cross the all-way stop C5";
  Autopilot ap;
  ap.Reset(0);
  env.Reset(0, route);
  bool halted_at_sign = false;
  for (int i = 0; i < 3000; ++i) {
    double sign_d = 1e9;
    const bool sign_ahead = env.monitor().next_stop_sign(&sign_d) >= 0 && sign_d < 5.0;  // in its zone
    const StepResult r = env.Step(ap.Act(env));
    for (const Event& e : r.info.events) EXPECT_NE(e.type, EventType::StopSign);
    if (sign_ahead && env.world().ego.speed() < 0.1 && env.world().time() > 1.0) halted_at_sign = true;
    if (r.terminated || r.truncated) break;
  }
  EXPECT_TRUE(halted_at_sign);
  EXPECT_EQ(env.monitor().end(), EpisodeEnd::Completed);
}

}  // namespace
}  // namespace sd
