// Tests for core/episode_monitor with hand-built WorldStates (no SUMO): collisions (the
// leaderboard's registration rules, ego speed and crossing recorded), red lights (rear
// crosses a red line), stop signs, outside lanes, completion, deviation, blocked, timeout,
// and the two termination modes. The map is a tiny T junction: A runs east 0..95 m into J1
// (signal or stop sign), on to B (105..200 m), left C, right E.
#include "core/episode_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/route_builder.hpp"
#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

using test::MakeTMap;
using test::TMap;

// One episode on a route of the T map: the ego drives along y = `y` (heading east).
struct Episode {
  TMap t;
  Route route;
  WorldState world;
  std::unique_ptr<EpisodeMonitor> monitor;

  Episode(MonitorConfig config, std::vector<std::string> edges = {"A", "B"}, LinkControl straight = LinkControl::Signal)
      : t(MakeTMap(straight)) {
    route = BuildRoute(t.map, edges, "test");
    world.dt = 0.1;
    world.stop_lines.assign(t.map.stop_lines.size(), SignalState::Green);
    monitor = std::make_unique<EpisodeMonitor>(std::make_shared<const TownModel>(t.map), std::move(config));
  }
  // A new monitor over the map as edited since (the town model is read-only).
  void Rebuild(MonitorConfig config) {
    monitor = std::make_unique<EpisodeMonitor>(std::make_shared<const TownModel>(t.map), std::move(config));
  }
  void Place(double x, double y, double yaw, double speed) {
    world.ego.pose = {x, y, yaw};
    world.ego.vx = speed;
    world.ego.vy = 0;
  }
  void Reset(double x, double y = 0, double yaw = 0, double speed = 0) {
    world.tick = 0;
    Place(x, y, yaw, speed);
    monitor->Reset(route, world);
  }
  const EventList& Step(double x, double y = 0, double yaw = 0, double speed = 5) {
    ++world.tick;
    Place(x, y, yaw, speed);
    return monitor->Update(world);
  }
  // Drives from x0 to x1 (east, y = 0) in steps of dx; returns the events of the whole drive.
  EventList Drive(double x0, double x1, double dx = 0.5, double speed = 5) {
    EventList out;
    for (double x = x0; x <= x1 + 1e-9; x += dx) {
      const EventList& ev = Step(x, 0, 0, speed);
      out.insert(out.end(), ev.begin(), ev.end());
      if (monitor->done()) break;
    }
    return out;
  }
};

int Count(const EventList& ev, EventType type) {
  return static_cast<int>(std::count_if(ev.begin(), ev.end(), [&](const Event& e) { return e.type == type; }));
}

TEST(EpisodeMonitor, DefaultsMatchTheSpec) {
  const MonitorConfig lb = DefaultLeaderboardMonitors(), tr = DefaultTrainingMonitors();
  EXPECT_EQ(lb.mode, "leaderboard");
  EXPECT_EQ(tr.mode, "training");
  EXPECT_DOUBLE_EQ(lb.blocked_time, 180.0);
  EXPECT_DOUBLE_EQ(tr.blocked_time, 90.0);
  EXPECT_DOUBLE_EQ(lb.blocked_speed, 0.1);
  EXPECT_DOUBLE_EQ(tr.blocked_speed, 0.1);
  EXPECT_DOUBLE_EQ(lb.deviation_limit, 30.0);
  EXPECT_DOUBLE_EQ(tr.deviation_limit, 3.5);
  EXPECT_DOUBLE_EQ(lb.timeout_per_metre, 0.8);
  EXPECT_DOUBLE_EQ(lb.timeout_base, 5.0);
  EXPECT_DOUBLE_EQ(lb.completion_fraction, 0.99);
  EXPECT_DOUBLE_EQ(lb.completion_distance, 10.0);
  EXPECT_DOUBLE_EQ(lb.stop_speed, 0.1);
  EXPECT_DOUBLE_EQ(lb.light_distance, 18.0);
  EXPECT_FALSE(lb.end_on_collision);
  EXPECT_FALSE(lb.end_on_red_light);
  EXPECT_TRUE(tr.end_on_collision);
  EXPECT_TRUE(tr.end_on_red_light);
  EXPECT_STREQ(EpisodeEndName(EpisodeEnd::RedLight), "red_light");
  EXPECT_STREQ(EpisodeEndName(EpisodeEnd::Completed), "completed");
}

// The collision event carries the other party's own simulator id and type; events without an
// actor carry none.
TEST(EpisodeMonitor, CollisionEventNamesTheActorsIdAndType) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(50);
  Actor car;
  car.uid = 4;
  car.id = "flow_north.12";
  car.type = "bold_driver";
  car.center = {53, 0};
  ep.world.actors = {car};
  const EventList ev = ep.Step(50, 0, 0, 0);
  ASSERT_EQ(Count(ev, EventType::CollisionVehicle), 1);
  EXPECT_EQ(ev.front().actor, 4);
  EXPECT_EQ(ev.front().actor_id, "flow_north.12");
  EXPECT_EQ(ev.front().actor_type, "bold_driver");
  EXPECT_EQ(ep.monitor->all_events().front().actor_id, "flow_north.12");
  ep.world.actors.clear();
  for (int i = 0; i < 2000 && !ep.monitor->done(); ++i) ep.Step(50, 0, 0, 0);  // stands: timeout or blocked
  ASSERT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->all_events().back().actor, -1);
  EXPECT_EQ(ep.monitor->all_events().back().actor_id, "");
  EXPECT_EQ(ep.monitor->all_events().back().actor_type, "");
}

TEST(EpisodeMonitor, ALongContactAndARetouchAreOneCollision) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(50);
  Actor car;
  car.uid = 7;
  car.center = {53, 0};  // ego front at 52.3, car rear at 50.75
  Actor beside;
  beside.uid = 8;
  beside.center = {50, 3.2};  // next lane: 0.95 + 0.9 < 3.2, no contact
  ep.world.actors = {car, beside};
  EventList all;
  for (int i = 0; i < 50; ++i) {
    const EventList& ev = ep.Step(50, 0, 0, 0);
    all.insert(all.end(), ev.begin(), ev.end());
  }
  ASSERT_EQ(Count(all, EventType::CollisionVehicle), 1);
  EXPECT_EQ(all.front().actor, 7);
  EXPECT_DOUBLE_EQ(all.front().ego_speed, 0.0);
  EXPECT_FALSE(all.front().on_crossing);
  EXPECT_FALSE(ep.monitor->done());  // leaderboard: infractions do not end the route
  // Separate, then touch again at the same place: still the one collision.
  ep.world.actors[0].center = {60, 0};
  EXPECT_EQ(Count(ep.Step(50, 0, 0, 0), EventType::CollisionVehicle), 0);
  ep.world.actors[0].center = {53, 0};
  EXPECT_EQ(Count(ep.Step(50, 0, 0, 0), EventType::CollisionVehicle), 0);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::CollisionVehicle), 1);
}

// Six pedestrians walking into a standing ego one after another (the crossing case of the
// dense-traffic runs): one collision in either mode; a collision 10 m further on is a second.
void SixPedestriansAtOneSpotThenOneFurtherOn(MonitorConfig config) {
  config.end_on_collision = false;
  Episode ep(std::move(config));
  ep.Reset(50);
  for (int k = 0; k < 6; ++k) {
    Actor ped;
    ped.uid = 100 + k;
    ped.kind = ActorKind::Pedestrian;
    ped.center = {51.5, -0.3 + 0.1 * k};
    ped.length = ped.width = 0.5;
    ep.world.actors = {ped};
    for (int i = 0; i < 4; ++i) ep.Step(50, 0, 0, 0);
  }
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::CollisionPedestrian), 1);
  ep.world.actors.clear();
  ep.Drive(50.5, 60, 0.5, 5);
  Actor car;
  car.uid = 9;
  car.center = {63, 0};
  ep.world.actors = {car};
  ep.Step(60, 0, 0, 5);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::CollisionVehicle), 1);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::CollisionPedestrian), 1);
  const auto& all = ep.monitor->all_events();
  const auto it =
      std::find_if(all.begin(), all.end(), [](const Event& e) { return e.type == EventType::CollisionVehicle; });
  ASSERT_NE(it, all.end());
  EXPECT_DOUBLE_EQ(it->ego_speed, 5.0);
}

TEST(EpisodeMonitor, LeaderboardRegistersCollisionsByAreaAndId) {
  SixPedestriansAtOneSpotThenOneFurtherOn(DefaultLeaderboardMonitors());
}

TEST(EpisodeMonitor, TrainingRegistersCollisionsByAreaAndId) {
  SixPedestriansAtOneSpotThenOneFurtherOn(DefaultTrainingMonitors());
}

TEST(EpisodeMonitor, EventsSayWhetherTheEgoStoodOnACrossing) {
  Episode ep(DefaultLeaderboardMonitors());
  Crossing zebra;
  zebra.shape = {{60, -4}, {60, 4}};  // across lane A at x = 60, 4 m wide
  zebra.width = 4;
  ep.t.map.crossings.push_back(zebra);
  ep.Rebuild(DefaultLeaderboardMonitors());
  ep.Reset(50);
  Actor ped;
  ped.uid = 3;
  ped.kind = ActorKind::Pedestrian;
  ped.length = ped.width = 0.5;
  ped.center = {62.5, 0};
  ep.world.actors = {ped};
  ep.Step(60, 0, 0, 0);  // the ego's centre on the zebra
  const auto& all = ep.monitor->all_events();
  ASSERT_EQ(Count(all, EventType::CollisionPedestrian), 1);
  EXPECT_TRUE(all.back().on_crossing);
  ep.world.actors[0].uid = 4;
  ep.world.actors[0].center = {82.5, 0};
  ep.Drive(60.5, 80, 0.5, 0);
  ASSERT_EQ(Count(ep.monitor->all_events(), EventType::CollisionPedestrian), 2);
  EXPECT_FALSE(ep.monitor->all_events().back().on_crossing);  // 20 m on: off the zebra
}

TEST(EpisodeMonitor, PedestrianCollisionAndTrainingEnd) {
  Episode ep(DefaultTrainingMonitors());
  ep.Reset(50);
  Actor ped;
  ped.uid = 3;
  ped.kind = ActorKind::Pedestrian;
  ped.center = {51, 0.5};
  ped.length = ped.width = 0.5;
  ep.world.actors = {ped};
  const EventList& ev = ep.Step(50, 0, 0, 2);
  ASSERT_EQ(Count(ev, EventType::CollisionPedestrian), 1);
  EXPECT_EQ(Count(ev, EventType::CollisionVehicle), 0);
  EXPECT_EQ(ev.front().actor, 3);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Collision);
  EXPECT_TRUE(ep.Step(50, 0, 0, 2).empty());  // nothing after the end
}

TEST(EpisodeMonitor, RedLightWhenTheRearCrossesARedLine) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(80, 0, 0, 5);
  ep.world.stop_lines[ep.t.stop_straight] = SignalState::Red;
  const EventList ev = ep.Drive(80.5, 120);
  ASSERT_EQ(Count(ev, EventType::RedLight), 1);
  // The rear (centre - 2.3 m) crosses the line at x = 95: centre between 97.3 and 97.8.
  for (const Event& e : ev)
    if (e.type == EventType::RedLight) {
      EXPECT_GE(e.x, 97.3 - 1e-9);
      EXPECT_LE(e.x, 97.8 + 1e-9);
    }
  EXPECT_FALSE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::None);
}

TEST(EpisodeMonitor, GreenLightOrAnotherLinksRedIsNoInfraction) {
  Episode green(DefaultTrainingMonitors());
  green.Reset(80, 0, 0, 5);
  EXPECT_EQ(Count(green.Drive(80.5, 120), EventType::RedLight), 0);
  EXPECT_FALSE(green.monitor->done());
  // The left turn's light is red, ours (straight) is green.
  Episode other(DefaultTrainingMonitors());
  other.Reset(80, 0, 0, 5);
  other.world.stop_lines[other.t.stop_left] = SignalState::Red;
  other.world.stop_lines[other.t.stop_right] = SignalState::Red;
  EXPECT_EQ(Count(other.Drive(80.5, 120), EventType::RedLight), 0);
  EXPECT_FALSE(other.monitor->done());
  // Red while the front is over the line but the rear has already crossed on green: fine.
  Episode late(DefaultTrainingMonitors());
  late.Reset(80, 0, 0, 5);
  late.Drive(80.5, 98);
  late.world.stop_lines[late.t.stop_straight] = SignalState::Red;
  EXPECT_EQ(Count(late.Drive(98.5, 110), EventType::RedLight), 0);
}

TEST(EpisodeMonitor, TrainingEndsOnRedLight) {
  Episode ep(DefaultTrainingMonitors());
  ep.Reset(80, 0, 0, 5);
  ep.world.stop_lines[ep.t.stop_straight] = SignalState::Red;
  const EventList ev = ep.Drive(80.5, 120);
  EXPECT_EQ(Count(ev, EventType::RedLight), 1);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::RedLight);
  EXPECT_LT(ep.world.ego.pose.x, 98.0);  // ended on the crossing tick
}

TEST(EpisodeMonitor, CompletesAtTheEndOfTheRoute) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(2, 0, 0, 5);
  ep.Drive(3, 150, 1.0);
  EXPECT_FALSE(ep.monitor->done());
  EXPECT_NEAR(ep.monitor->route_completion(), 0.75, 0.02);
  const EventList ev = ep.Drive(151, 200, 1.0);
  EXPECT_EQ(Count(ev, EventType::RouteCompleted), 1);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Completed);
  EXPECT_DOUBLE_EQ(ep.monitor->route_completion(), 1.0);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::RedLight), 0);
  EXPECT_GT(ep.world.ego.pose.x, 190.0);
}

TEST(EpisodeMonitor, LeaderboardDeviationBeyondThirtyMetres) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(50, 0, 0, 5);
  ep.Step(51, -25, 0, 5);
  EXPECT_FALSE(ep.monitor->done());
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::RouteDeviation), 0);
  const EventList& ev = ep.Step(52, -31, 0, 5);
  ASSERT_EQ(Count(ev, EventType::RouteDeviation), 1);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Deviation);
}

TEST(EpisodeMonitor, TrainingDeviationNeedsGrowingDistance) {
  Episode ep(DefaultTrainingMonitors());
  ep.Reset(50, 0, 0, 5);
  ep.Step(51, -3.0, 0, 5);
  EXPECT_FALSE(ep.monitor->done());
  ep.Step(52, -4.0, 0, 5);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Deviation);
}

TEST(EpisodeMonitor, BlockedAfterTheConfiguredStillTime) {
  MonitorConfig cfg = DefaultLeaderboardMonitors();
  cfg.blocked_time = 2.0;
  Episode ep(cfg);
  ep.Reset(10);
  for (int i = 1; i < 20; ++i) {
    ep.Step(10, 0, 0, 0.05);  // below 0.1 m/s counts as still
    ASSERT_FALSE(ep.monitor->done()) << "tick " << i;
  }
  ep.Step(10, 0, 0, 0.0);
  EXPECT_TRUE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Blocked);
  // Moving resets the still time.
  Episode moving(cfg);
  moving.Reset(10);
  for (int i = 1; i <= 60; ++i) moving.Step(10, 0, 0, i % 15 == 0 ? 0.5 : 0.0);
  EXPECT_FALSE(moving.monitor->done());
}

TEST(EpisodeMonitor, BlockedAtExactlyTheDefaultTimesWithTenthSecondTicks) {
  for (const MonitorConfig& base : {DefaultLeaderboardMonitors(), DefaultTrainingMonitors()}) {
    MonitorConfig cfg = base;
    cfg.timeout_base = 1e4;  // keep the timeout out of the way
    Episode ep(cfg);
    ep.Reset(10);
    const int ticks = static_cast<int>(std::lround(cfg.blocked_time / 0.1));
    int blocked_at = -1;
    for (int i = 1; i <= ticks + 5 && blocked_at < 0; ++i)
      if (Count(ep.Step(10, 0, 0, 0), EventType::Blocked) > 0) blocked_at = i;
    EXPECT_EQ(blocked_at, ticks) << cfg.mode << ": still for " << cfg.blocked_time << " s at dt 0.1";
    EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Blocked);
  }
}

TEST(EpisodeMonitor, TimeoutAfterPointEightSecondsPerMetrePlusFive) {
  Episode ep(DefaultLeaderboardMonitors());
  const double limit = 0.8 * ep.route.length + 5.0;
  EXPECT_NEAR(limit, 165.0, 1e-6);
  ep.Reset(10);
  double ended_at = -1;
  for (int i = 1; i < 2000 && ended_at < 0; ++i) {
    // Not moving along the route, but faster than "blocked".
    if (Count(ep.Step(10, 0, 0, 1.0), EventType::Timeout) > 0) ended_at = ep.world.time();
    if (ended_at < 0) {
      ASSERT_FALSE(ep.monitor->done()) << ep.world.time();
    }
  }
  EXPECT_GT(ended_at, limit - 1e-9);
  EXPECT_LE(ended_at, limit + 0.1 + 1e-9);
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Timeout);
}

TEST(EpisodeMonitor, StopSignRunWithoutStopping) {
  Episode ep(DefaultLeaderboardMonitors(), {"A", "B"}, LinkControl::Stop);
  ep.Reset(80, 0, 0, 5);
  double d = 0;
  EXPECT_EQ(ep.monitor->next_stop_sign(&d), ep.t.stop_straight);
  EXPECT_NEAR(d, 95.0 - 82.3, 1e-6);
  const EventList ev = ep.Drive(80.5, 120);
  ASSERT_EQ(Count(ev, EventType::StopSign), 1);
  EXPECT_EQ(Count(ev, EventType::RedLight), 0);
  // Judged when the front (centre + 2.3 m) passes the line at x = 95.
  for (const Event& e : ev)
    if (e.type == EventType::StopSign) {
      EXPECT_GE(e.x, 92.7 - 1e-9);
      EXPECT_LE(e.x, 93.2 + 1e-9);
    }
  EXPECT_FALSE(ep.monitor->done());
  EXPECT_EQ(ep.monitor->next_stop_sign(), -1);
}

TEST(EpisodeMonitor, StopSignSatisfiedByStoppingInTheZone) {
  Episode ep(DefaultLeaderboardMonitors(), {"A", "B"}, LinkControl::Stop);
  ep.Reset(80, 0, 0, 5);
  ep.Drive(80.5, 90);  // front at 92.3: inside the 5 m zone
  EXPECT_EQ(ep.monitor->next_stop_sign(), ep.t.stop_straight);
  ep.Step(90, 0, 0, 0.05);
  EXPECT_EQ(ep.monitor->next_stop_sign(), -1);  // satisfied
  const EventList ev = ep.Drive(90.5, 120);
  EXPECT_EQ(Count(ev, EventType::StopSign), 0);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::StopSign), 0);
}

TEST(EpisodeMonitor, StoppingBeforeTheZoneDoesNotCount) {
  Episode ep(DefaultLeaderboardMonitors(), {"A", "B"}, LinkControl::Stop);
  ep.Reset(80, 0, 0, 5);
  ep.Drive(80.5, 85);  // front at 87.3: 7.7 m before the line, outside the zone
  ep.Step(85, 0, 0, 0.0);
  EXPECT_EQ(Count(ep.Drive(85.5, 120), EventType::StopSign), 1);
}

TEST(EpisodeMonitor, AffectedByRedLightWithinEighteenMetres) {
  Episode ep(DefaultLeaderboardMonitors());
  const int line = ep.t.stop_straight;
  ep.world.stop_lines[line] = SignalState::Red;
  ep.Reset(60, 0, 0, 5);
  ep.Step(70, 0, 0, 5);  // front at 72.3: 22.7 m to the line
  EXPECT_FALSE(ep.monitor->affected_by_red_light(ep.world));
  ep.Step(74.2, 0, 0, 5);  // 18.5 m
  EXPECT_FALSE(ep.monitor->affected_by_red_light(ep.world));
  ep.Step(75.2, 0, 0, 5);  // 17.5 m
  EXPECT_TRUE(ep.monitor->affected_by_red_light(ep.world));
  double d = 0;
  EXPECT_EQ(ep.monitor->next_signal(&d), line);
  EXPECT_NEAR(d, 17.5, 0.05);
  ep.Step(80, 0, 0, 5);
  EXPECT_TRUE(ep.monitor->affected_by_red_light(ep.world));
  ep.world.stop_lines[line] = SignalState::Yellow;
  EXPECT_TRUE(ep.monitor->affected_by_red_light(ep.world));
  ep.world.stop_lines[line] = SignalState::Green;
  EXPECT_FALSE(ep.monitor->affected_by_red_light(ep.world));
  // Once crossed, the line no longer affects the ego.
  ep.Drive(80.5, 100);
  ep.world.stop_lines[line] = SignalState::Red;
  EXPECT_FALSE(ep.monitor->affected_by_red_light(ep.world));
  EXPECT_EQ(ep.monitor->next_signal(&d), -1);
}

TEST(EpisodeMonitor, DrivingBesideTheRoadAccumulatesOutsideFraction) {
  Episode ep(DefaultLeaderboardMonitors());
  ep.Reset(10, -5, 0, 5);  // 5 m right of lane A's centre (half width 1.6)
  EventList all;
  for (int x = 11; x <= 60; ++x) {
    const EventList& ev = ep.Step(x, -5, 0, 5);
    all.insert(all.end(), ev.begin(), ev.end());
  }
  EXPECT_EQ(Count(all, EventType::OutsideLanes), 1);  // once per excursion
  EXPECT_NEAR(ep.monitor->outside_fraction(), 50.0 / ep.route.length, 1e-6);
  // Back on the lane: the fraction stays.
  for (int x = 61; x <= 110; ++x) ep.Step(x, 0, 0, 5);
  EXPECT_NEAR(ep.monitor->outside_fraction(), 50.0 / ep.route.length, 0.03);
  EXPECT_FALSE(ep.monitor->done());
}

TEST(EpisodeMonitor, OnTheLaneNothingIsOutside) {
  Episode ep(DefaultLeaderboardMonitors(), {"A", "C"});
  ep.Reset(1, 0, 0, 5);
  for (std::size_t i = 2; i < ep.route.waypoints.size(); ++i) {
    const RouteWaypoint& w = ep.route.waypoints[i];
    ep.Step(w.position.x(), w.position.y(), w.yaw, 5);
  }
  EXPECT_DOUBLE_EQ(ep.monitor->outside_fraction(), 0.0);
  EXPECT_EQ(Count(ep.monitor->all_events(), EventType::OutsideLanes), 0);
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Completed);
}

}  // namespace
}  // namespace sd

namespace sd {
namespace {

// Actors beyond the sensing radius that still touch the ego (WorldState::contact_actors) are
// collisions as much as sensed ones: the sensing radius never hides one.
TEST(EpisodeMonitor, ContactActorsCollideLikeSensedOnes) {
  Episode ep(DefaultTrainingMonitors());
  ep.Reset(50);
  Actor car;
  car.uid = 9;
  car.center = {53, 0};  // overlapping the ego's front
  ep.world.contact_actors = {car};
  const EventList& ev = ep.Step(50, 0, 0, 2);
  ASSERT_EQ(Count(ev, EventType::CollisionVehicle), 1);
  EXPECT_EQ(ev.front().actor, 9);
  EXPECT_EQ(ep.monitor->end(), EpisodeEnd::Collision);
}

}  // namespace
}  // namespace sd
