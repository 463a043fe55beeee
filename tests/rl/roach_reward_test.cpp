// ROACH's reward terms on hand-made ticks of the core tests' T junction (no SUMO).
#include "rl/roach_reward.hpp"

#include <gtest/gtest.h>

#include "core/lane_locator.hpp"
#include "core/route_builder.hpp"
#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

struct Tick {
  test::TMap t = test::MakeTMap();
  Route route = BuildRoute(t.map, {"A", "B"}, "r");
  WorldState world;
  EpisodeMonitor monitor{std::make_shared<const TownModel>(t.map), DefaultTrainingMonitors()};
  LaneLocator roads{t.map};
  Tick(double x, double y, double yaw, double speed) {
    world.stop_lines.assign(t.map.stop_lines.size(), SignalState::Green);
    world.ego.pose = {x, y, yaw};
    world.ego.vx = speed;
    monitor.Reset(route, world);
  }
  RewardTerms Reward(double prev_steer = 0) {
    const EventList& ev = monitor.Update(world);
    return RoachReward(RewardConfig{}, world, monitor, ev, prev_steer, &roads);
  }
};

Actor Vehicle(double x, double y) {
  Actor a;
  a.uid = 1;
  a.center = {x, y};
  return a;
}

TEST(RoachReward, FreeRoadAsksForSixMetresPerSecond) {
  Tick k(20, 0, 0, 3.0);
  const RewardTerms r = k.Reward();
  EXPECT_DOUBLE_EQ(r.desired_speed, 6.0);
  EXPECT_NEAR(r.speed, 1.0 - 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(r.position, 0.0, 1e-9);
  EXPECT_NEAR(r.rotation, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.action, 0.0);
  EXPECT_DOUBLE_EQ(r.terminal, 0.0);
}

TEST(RoachReward, VehicleAheadLowersTheDesiredSpeed) {
  Tick k(20, 0, 0, 2.0);
  k.world.actors.push_back(Vehicle(29, 0));  // 9 m ahead: 6 * clip(9 - 8, 0, 5) / 5
  EXPECT_NEAR(k.Reward().desired_speed, 1.2, 1e-9);
  Tick behind(20, 0, 0, 2.0);
  behind.world.actors.push_back(Vehicle(12, 0));  // behind the ego: no effect
  EXPECT_DOUBLE_EQ(behind.Reward().desired_speed, 6.0);
  Tick side(20, 0, 0, 2.0);
  side.world.actors.push_back(Vehicle(22, 8));  // outside the 45-degree cone
  EXPECT_DOUBLE_EQ(side.Reward().desired_speed, 6.0);
}

TEST(RoachReward, RedLightAheadLowersTheDesiredSpeed) {
  // The straight link's stop line is at x = 95; the ego's front is at 88 + 2.3 = 90.3 m.
  Tick k(88, 0, 0, 4.0);
  k.world.stop_lines[k.t.stop_straight] = SignalState::Red;
  double d = 0;
  ASSERT_EQ(k.monitor.next_signal(&d), k.t.stop_straight);
  const RewardTerms r = k.Reward();
  EXPECT_NEAR(r.desired_speed, 6.0 * std::clamp(d - 5.0, 0.0, 5.0) / 5.0, 1e-6);
  EXPECT_LT(r.desired_speed, 6.0);
}

TEST(RoachReward, PositionRotationAndActionTerms) {
  Tick k(30, 1.0, 0.2, 6.0);
  const RewardTerms r = k.Reward(/*prev_steer=*/0.0);
  EXPECT_NEAR(r.position, -0.5, 1e-6);  // 1 m off the route / 2
  EXPECT_NEAR(r.rotation, -0.2, 1e-9);  // heading error
  Tick s(30, 0, 0, 6.0);
  s.world.ego.control.steer = 0.3;
  EXPECT_DOUBLE_EQ(s.Reward(/*prev_steer=*/0.0).action, -0.1);
  Tick still(30, 0, 0, 6.0);
  still.world.ego.control.steer = 0.005;
  EXPECT_DOUBLE_EQ(still.Reward(/*prev_steer=*/0.0).action, 0.0);
}

TEST(RoachReward, CollisionTerminalAddsMinusSpeed) {
  Tick k(30, 0, 0, 3.0);
  k.world.actors.push_back(Vehicle(32, 0));  // overlapping the ego
  const RewardTerms r = k.Reward();
  ASSERT_TRUE(k.monitor.done());
  EXPECT_NEAR(r.terminal, -1.0 - 3.0, 1e-9);
}

}  // namespace
}  // namespace sd
