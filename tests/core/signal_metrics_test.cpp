// Tests for core/signal_metrics on the hand-built T junction (tests/core/t_junction_map.hpp):
// A runs east 0..95 m into J1, whose straight link (stop line at x = 95) has a light.
#include "core/signal_metrics.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "core/route_builder.hpp"
#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

using test::MakeTMap;

struct Drive {
  test::TMap t = MakeTMap(LinkControl::Signal);
  Route route;
  WorldState world;
  std::unique_ptr<EpisodeMonitor> monitor;
  std::unique_ptr<SignalMetrics> metrics;

  Drive() {
    t.map.traffic_lights[0].phases.push_back({4, 4, 4, "yyy"});  // the light's yellow: 4 s
    route = BuildRoute(t.map, {"A", "B"}, "test");
    world.dt = 0.1;
    world.stop_lines.assign(t.map.stop_lines.size(), SignalState::Green);
    monitor = std::make_unique<EpisodeMonitor>(std::make_shared<const TownModel>(t.map), DefaultLeaderboardMonitors());
    metrics = std::make_unique<SignalMetrics>(t.map, SignalMetricsConfig{});
  }
  void Place(double x, double speed) {
    world.ego.pose = {x, 0, 0};
    world.ego.vx = speed;
  }
  void Reset(double x, double speed) {
    Place(x, speed);
    monitor->Reset(route, world);
    metrics->Reset(route, world);
  }
  void Step(double x, double speed) {
    ++world.tick;
    Place(x, speed);
    const EventList& ev = monitor->Update(world);
    metrics->Update(world, *monitor, ev);
  }
  SignalState& light() { return world.stop_lines[t.stop_straight]; }
};

TEST(SignalMetrics, RedRunCountsPerKmAndPerSignalPassed) {
  Drive d;
  d.Reset(50, 10);
  d.light() = SignalState::Red;
  for (double x = 51; x <= 150; x += 1) d.Step(x, 10);
  const SignalReport r = d.metrics->Report();
  EXPECT_EQ(r.red_runs, 1);
  EXPECT_EQ(r.signals_passed, 1);
  EXPECT_NEAR(r.distance_m, 100, 1e-6);
  EXPECT_NEAR(r.red_runs_per_km, 10, 1e-6);
  EXPECT_DOUBLE_EQ(r.red_runs_per_signal, 1.0);
}

TEST(SignalMetrics, StopPastTheLineIsOvershootAndTheWaitIsTimed) {
  Drive d;
  d.Reset(80, 5);
  d.light() = SignalState::Red;
  // It stops with the front bumper (centre + half its length) past the line at x = 95.
  for (double x = 81; x < 93.2; x += 1) d.Step(x, 5);
  for (int k = 0; k < 30; ++k) d.Step(93.2, 0);  // 3 s standing at red
  const SignalReport r = d.metrics->Report();
  EXPECT_EQ(r.stops_at_red, 1);
  EXPECT_NEAR(r.overshoot_max_m, 93.2 + 0.5 * d.world.ego.length - 95.0, 1e-6);
  EXPECT_NEAR(r.stopped_at_red_s, 3.0, 1e-6);
  EXPECT_EQ(r.red_runs, 0);
}

TEST(SignalMetrics, YellowInTheDilemmaZoneAndWhatTheEgoDid) {
  // 14 m/s, 20 m before the line: stopping needs 32.7 m at 3 m/s^2, and 4 s of yellow
  // would carry it 56 m, so it can reach the line: no dilemma.
  Drive reach;
  reach.Reset(70, 14);
  reach.Step(72, 14);
  reach.light() = SignalState::Yellow;
  reach.Step(73, 14);
  EXPECT_EQ(reach.metrics->Report().dilemma_events, 0);
  // At 6 m/s with the front 5 m before the line it can neither stop (6 m) nor reach the line
  // in a 0.5 s yellow; it drives on and runs the red.
  Drive stuck;
  stuck.t.map.traffic_lights[0].phases.back().duration = 0.5;
  stuck.Reset(80, 6);
  stuck.Step(90 - 0.5 * stuck.world.ego.length, 6);  // front at 90: 5 m to go
  stuck.light() = SignalState::Yellow;
  stuck.Step(90.1 - 0.5 * stuck.world.ego.length, 6);
  EXPECT_EQ(stuck.metrics->Report().dilemma_events, 1);
  stuck.light() = SignalState::Red;
  for (double x = 88; x < 110; x += 0.5) stuck.Step(x, 6);
  const SignalReport r = stuck.metrics->Report();
  EXPECT_EQ(r.dilemma_ran_red, 1);
  EXPECT_EQ(r.dilemma_cleared + r.dilemma_stopped, 0);
}

TEST(SignalMetrics, ClassifierConfusionCounts) {
  Drive d;
  d.Reset(10, 0);
  d.metrics->AddClassifierTick(true, true);
  d.metrics->AddClassifierTick(true, false);
  d.metrics->AddClassifierTick(false, true);
  d.metrics->AddClassifierTick(false, true);
  d.metrics->AddClassifierTick(false, false);
  const SignalReport r = d.metrics->Report();
  EXPECT_TRUE(r.classifier_ran);
  EXPECT_DOUBLE_EQ(r.precision(), 0.5);
  EXPECT_DOUBLE_EQ(r.recall(), 1.0 / 3.0);
  EXPECT_NEAR(r.f1(), 0.4, 1e-12);
}

// SUMO's side rides along: the background vehicles of each tick reach TrafficFlow.
TEST(SignalMetrics, BackgroundTrafficFromTheWorldIsInTheReport) {
  Drive d;
  d.Reset(10, 0);
  d.world.background = {{0, 0.0, 1.0, d.t.a}, {1, 6.0, 0.0, d.t.a}};
  d.Step(10, 0);
  d.world.background = {{0, 0.0, 1.1, d.t.a}, {1, 6.0, 0.2, d.t.via_straight}};
  d.Step(10, 0);
  const SignalReport r = d.metrics->Report();
  EXPECT_TRUE(r.traffic.ran);
  EXPECT_EQ(r.traffic.vehicles, 2);
  EXPECT_NEAR(r.traffic.waiting_s, 0.2, 1e-9);    // uid 0 stood both ticks
  EXPECT_NEAR(r.traffic.time_loss_s, 1.3, 1e-9);  // 1.1 + 0.2
  EXPECT_EQ(r.traffic.junction_passes, 1);        // uid 1 entered J1
  d.metrics->Reset(d.route, d.world);
  EXPECT_FALSE(d.metrics->Report().traffic.ran);
}

}  // namespace
}  // namespace sd
