// Tests for core/traffic_flow on the hand-built T junction (tests/core/t_junction_map.hpp):
// lane A runs into the signalised junction J1 (stop lines on A), Ar leaves it.
#include "core/traffic_flow.hpp"

#include <gtest/gtest.h>

#include "tests/core/t_junction_map.hpp"

namespace sd {
namespace {

using test::MakeTMap;

TEST(TrafficFlow, WaitingTimeIsTimeAtHaltingSpeedPerVehicleSeen) {
  const test::TMap t = MakeTMap();
  TrafficFlow flow(t.map);
  for (int tick = 0; tick < 30; ++tick) {
    // uid 0 stands for 2 s (20 ticks at <= 0.1 m/s) then drives; uid 1 always drives.
    const double v0 = tick < 20 ? 0.05 : 5.0;
    flow.Update({{0, v0, 0.0, t.a}, {1, 8.0, 0.0, t.b}}, 0.1);
  }
  const TrafficFlowReport r = flow.Report();
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.vehicles, 2);
  EXPECT_NEAR(r.duration_s, 3.0, 1e-9);
  EXPECT_NEAR(r.waiting_s, 2.0, 1e-9);
  EXPECT_NEAR(r.mean_waiting_s(), 1.0, 1e-9);
}

// The backend samples once a second: a sample stands for the ticks since the previous one.
TEST(TrafficFlow, ASampleCountsForTheTicksSinceThePreviousOne) {
  const test::TMap t = MakeTMap();
  TrafficFlow flow(t.map);
  for (int tick = 1; tick <= 30; ++tick) {
    const bool sample = tick % 10 == 0;  // ticks 10, 20, 30
    const double v0 = tick <= 20 ? 0.0 : 5.0;
    flow.Update(sample ? std::vector<BackgroundVehicle>{{0, v0, 0.0, t.a}} : std::vector<BackgroundVehicle>{}, 0.1);
  }
  const TrafficFlowReport r = flow.Report();
  EXPECT_EQ(r.vehicles, 1);
  EXPECT_NEAR(r.duration_s, 3.0, 1e-9);
  EXPECT_NEAR(r.waiting_s, 2.0, 1e-9);  // two samples at rest, 1 s each
  TrafficFlow none(t.map);
  none.Update({}, 0.1);
  EXPECT_FALSE(none.Report().ran);  // no vehicle ever reported: no traffic metrics
}

TEST(TrafficFlow, TimeLossIsEachVehiclesLastReportedValueSummed) {
  const test::TMap t = MakeTMap();
  TrafficFlow flow(t.map);
  flow.Update({{0, 5, 1.0, t.a}, {1, 5, 0.5, t.b}}, 0.1);
  flow.Update({{0, 5, 3.0, t.a}}, 0.1);  // uid 1 arrived: its last value stays
  const TrafficFlowReport r = flow.Report();
  EXPECT_NEAR(r.time_loss_s, 3.5, 1e-9);
  EXPECT_NEAR(r.mean_time_loss_s(), 1.75, 1e-9);
}

TEST(TrafficFlow, LeavingASignalisedApproachIntoAnotherEdgePassesTheJunctionOnce) {
  const test::TMap t = MakeTMap();
  TrafficFlow flow(t.map);
  EXPECT_EQ(flow.Report().signalised_junctions, 1);
  const std::vector<std::vector<BackgroundVehicle>> ticks = {
      {{0, 5, 0, t.a}, {1, 5, 0, t.ar}, {2, 5, 0, t.a}},
      {{0, 5, 0, t.via_straight}, {1, 5, 0, t.ar}, {2, 5, 0, t.a}},  // uid 0 enters J1
      {{0, 5, 0, t.b}, {1, 5, 0, t.ar}, {2, 5, 0, t.via_left}},      // uid 2 enters J1
      {{0, 5, 0, t.b}, {1, 5, 0, t.ar}, {2, 5, 0, t.c}},             // leaving J1: no pass
  };
  for (const auto& tick : ticks) flow.Update(tick, 900.0);  // 4 ticks: 1 h
  const TrafficFlowReport r = flow.Report();
  EXPECT_EQ(r.junction_passes, 2);  // Ar leaves J1 (not an approach of a signal)
  EXPECT_NEAR(r.passes_per_junction_hour(), 2.0, 1e-9);
}

TEST(TrafficFlow, ResetForgetsTheEpisodeAndSumsAddEpisodes) {
  const test::TMap t = MakeTMap();
  TrafficFlow flow(t.map);
  flow.Update({{0, 0, 2.0, t.a}}, 1.0);
  const TrafficFlowReport first = flow.Report();
  flow.Reset();
  EXPECT_FALSE(flow.Report().ran);
  EXPECT_EQ(flow.Report().vehicles, 0);
  flow.Update({{0, 5, 1.0, t.a}, {1, 0, 3.0, t.b}}, 1.0);
  const TrafficFlowReport second = flow.Report();
  const TrafficFlowReport sum = SumFlowReports({first, TrafficFlowReport{}, second});
  EXPECT_TRUE(sum.ran);
  EXPECT_EQ(sum.vehicles, 3);
  EXPECT_NEAR(sum.waiting_s, 2.0, 1e-9);
  EXPECT_NEAR(sum.time_loss_s, 6.0, 1e-9);
  EXPECT_NEAR(sum.duration_s, 2.0, 1e-9);
  EXPECT_EQ(sum.signalised_junctions, 1);
  EXPECT_FALSE(SumFlowReports({TrafficFlowReport{}}).ran);
}

}  // namespace
}  // namespace sd
