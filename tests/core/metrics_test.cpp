// Tests for core/metrics and core/infraction: leaderboard 1.0 scoring and aggregates.
#include "core/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sd {
namespace {

Event Ev(EventType t) { return Event{t}; }

TEST(Metrics, EventNamesSnakeCase) {
  EXPECT_STREQ(EventName(EventType::CollisionVehicle), "collision_vehicle");
  EXPECT_STREQ(EventName(EventType::CollisionPedestrian), "collision_pedestrian");
  EXPECT_STREQ(EventName(EventType::CollisionLayout), "collision_layout");
  EXPECT_STREQ(EventName(EventType::RedLight), "red_light");
  EXPECT_STREQ(EventName(EventType::StopSign), "stop_sign");
  EXPECT_STREQ(EventName(EventType::OutsideLanes), "outside_lanes");
  EXPECT_STREQ(EventName(EventType::RouteDeviation), "route_deviation");
  EXPECT_STREQ(EventName(EventType::Blocked), "blocked");
  EXPECT_STREQ(EventName(EventType::Timeout), "timeout");
  EXPECT_STREQ(EventName(EventType::RouteCompleted), "route_completed");
  EXPECT_STREQ(EventName(EventType::NumericalError), "numerical_error");
}

TEST(Metrics, LeaderboardProductOfFactors) {
  const EventList ev{Ev(EventType::CollisionVehicle), Ev(EventType::RedLight), Ev(EventType::CollisionVehicle)};
  const RouteScore s = ScoreRoute(ev, 0.8, 0.0);
  EXPECT_NEAR(s.infraction_score, 0.6 * 0.6 * 0.7, 1e-12);
  EXPECT_NEAR(s.driving_score, 0.8 * 0.6 * 0.6 * 0.7, 1e-12);
  EXPECT_NEAR(s.route_completion, 0.8, 1e-12);
  EXPECT_EQ(s.infractions.at("collision_vehicle"), 2);
  EXPECT_EQ(s.infractions.at("red_light"), 1);
  EXPECT_EQ(s.infractions.at("stop_sign"), 0);
}

TEST(Metrics, AllFactorsAndNonPenalisedEvents) {
  const EventList ev{Ev(EventType::CollisionPedestrian), Ev(EventType::CollisionLayout), Ev(EventType::StopSign),
                     Ev(EventType::RouteDeviation),      Ev(EventType::Blocked),         Ev(EventType::Timeout),
                     Ev(EventType::OutsideLanes),        Ev(EventType::NumericalError),  Ev(EventType::RouteCompleted)};
  const RouteScore s = ScoreRoute(ev, 1.0, 0.0);
  EXPECT_NEAR(s.infraction_score, 0.5 * 0.65 * 0.8, 1e-12);
  EXPECT_EQ(s.infractions.at("route_deviation"), 1);
  EXPECT_EQ(s.infractions.at("blocked"), 1);
  EXPECT_EQ(s.infractions.at("timeout"), 1);
  EXPECT_EQ(s.infractions.at("outside_lanes"), 1);
  EXPECT_EQ(s.infractions.at("numerical_error"), 1);
  EXPECT_EQ(s.infractions.count("route_completed"), 0u);
}

TEST(Metrics, OutsideFractionScalesInfractionScore) {
  const RouteScore s = ScoreRoute({Ev(EventType::StopSign)}, 0.5, 0.25);
  EXPECT_NEAR(s.infraction_score, 0.8 * 0.75, 1e-12);
  EXPECT_NEAR(s.driving_score, 0.5 * 0.8 * 0.75, 1e-12);
  EXPECT_NEAR(ScoreRoute({}, 1.0, 1.5).infraction_score, 0.0, 1e-12);  // clamped at 0
}

TEST(Metrics, EmptyLogIsPerfect) {
  const RouteScore s = ScoreRoute({}, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(s.infraction_score, 1.0);
  EXPECT_DOUBLE_EQ(s.driving_score, 1.0);
  EXPECT_EQ(s.infractions.size(), 10u);  // every event name but route_completed
  for (const auto& [name, n] : s.infractions) EXPECT_EQ(n, 0) << name;
  EXPECT_DOUBLE_EQ(ScoreRoute({}, 0.0, 0.0).driving_score, 0.0);
}

TEST(Metrics, CustomFactors) {
  PenaltyFactors f;
  f.red_light = 0.5;
  EXPECT_NEAR(ScoreRoute({Ev(EventType::RedLight)}, 1.0, 0.0, f).driving_score, 0.5, 1e-12);
}

TEST(Metrics, MeanOverAllStdOverGroups) {
  // Seeds 7 and 9: per-seed means 2 and 5 (unequal group sizes).
  const std::vector<double> v{1, 2, 3, 5, 5};
  const std::vector<int> g{7, 7, 7, 9, 9};
  const MeanStd m = MeanOverAllStdOverGroups(v, g);
  EXPECT_NEAR(m.mean, 16.0 / 5.0, 1e-12);
  EXPECT_NEAR(m.std, 1.5, 1e-12);  // population std of {2, 5}
  const MeanStd one = MeanOverAllStdOverGroups({1, 2, 3}, {4, 4, 4});
  EXPECT_NEAR(one.mean, 2, 1e-12);
  EXPECT_EQ(one.std, 0.0);
  const MeanStd none = MeanOverAllStdOverGroups({}, {});
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.std, 0.0);
  const MeanStd three = MeanOverAllStdOverGroups({0, 3, 6}, {-1, 100, 5});
  EXPECT_NEAR(three.std, std::sqrt(6.0), 1e-12);
}

}  // namespace
}  // namespace sd
