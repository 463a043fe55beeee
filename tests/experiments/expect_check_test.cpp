// The `expect:` check of `sumodrive batch` on a hand-written aggregate (summary.json's
// "aggregate"): a min or a max missed, both met, a bound on the boundary, each metric, the
// order of several misses, unset sides, and the message printed for a miss.
#include "experiments/expect_check.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace sd {
namespace {

// DS 0.62, RC 0.9, IS 0.7 over three episodes.
const nlohmann::json kAggregate = nlohmann::json::parse(R"({
  "driving_score": {"mean": 0.62, "std": 0.05},
  "route_completion": {"mean": 0.9, "std": 0.02},
  "infraction_score": {"mean": 0.7, "std": 0.04},
  "infractions": {"collision_vehicle": 1, "red_light": 2},
  "episodes": 3
})");

ExpectBound Min(const std::string& metric, double min) {
  ExpectBound b;
  b.metric = metric;
  b.has_min = true;
  b.min = min;
  return b;
}

ExpectBound Max(const std::string& metric, double max) {
  ExpectBound b;
  b.metric = metric;
  b.has_max = true;
  b.max = max;
  return b;
}

ExpectBound Between(const std::string& metric, double min, double max) {
  ExpectBound b = Min(metric, min);
  b.has_max = true;
  b.max = max;
  return b;
}

TEST(ExpectCheck, AMissedMinIsReportedWithTheMean) {
  const auto missed = MissedExpectations(kAggregate, {Min("driving_score", 0.8)});
  ASSERT_EQ(missed.size(), 1u);
  EXPECT_EQ(missed[0].bound.metric, "driving_score");
  EXPECT_EQ(missed[0].mean, 0.62);
  EXPECT_EQ(DescribeMiss(missed[0]), "driving_score mean 0.620 is outside [0.800000, -]");
}

TEST(ExpectCheck, AMissedMaxIsReportedWithTheMean) {
  const auto missed = MissedExpectations(kAggregate, {Max("infraction_score", 0.5)});
  ASSERT_EQ(missed.size(), 1u);
  EXPECT_EQ(missed[0].bound.metric, "infraction_score");
  EXPECT_EQ(missed[0].mean, 0.7);
  EXPECT_EQ(DescribeMiss(missed[0]), "infraction_score mean 0.700 is outside [-, 0.500000]");
}

TEST(ExpectCheck, BoundsMetOnBothSidesAndOnTheBoundaryAreNotMissed) {
  EXPECT_TRUE(MissedExpectations(kAggregate, {Between("route_completion", 0.8, 1.0)}).empty());
  EXPECT_TRUE(MissedExpectations(kAggregate, {Between("route_completion", 0.9, 0.9)}).empty()) << "inclusive";
  EXPECT_TRUE(MissedExpectations(kAggregate, {Min("driving_score", 0.62), Max("infraction_score", 0.7)}).empty());
  EXPECT_TRUE(MissedExpectations(kAggregate, {}).empty());
}

TEST(ExpectCheck, BothSidesOfOneBoundAreChecked) {
  const auto low = MissedExpectations(kAggregate, {Between("route_completion", 0.95, 1.0)});
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(DescribeMiss(low[0]), "route_completion mean 0.900 is outside [0.950000, 1.000000]");
  const auto high = MissedExpectations(kAggregate, {Between("route_completion", 0.5, 0.85)});
  ASSERT_EQ(high.size(), 1u);
  EXPECT_EQ(high[0].mean, 0.9);
}

TEST(ExpectCheck, EachMetricIsReadFromItsOwnEntry) {
  // A min just above each metric's mean misses only that metric, with that metric's mean.
  const std::vector<std::pair<std::string, double>> means = {
      {"driving_score", 0.62}, {"route_completion", 0.9}, {"infraction_score", 0.7}};
  for (const auto& [metric, mean] : means) {
    const auto missed = MissedExpectations(kAggregate, {Min(metric, mean + 0.01)});
    ASSERT_EQ(missed.size(), 1u) << metric;
    EXPECT_EQ(missed[0].bound.metric, metric);
    EXPECT_EQ(missed[0].mean, mean) << metric;
    EXPECT_TRUE(MissedExpectations(kAggregate, {Min(metric, mean - 0.01)}).empty()) << metric;
  }
}

TEST(ExpectCheck, SeveralMissesComeInTheConfigsOrder) {
  const auto missed = MissedExpectations(
      kAggregate, {Max("infraction_score", 0.1), Min("route_completion", 0.5), Min("driving_score", 0.9)});
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_EQ(missed[0].bound.metric, "infraction_score");
  EXPECT_EQ(missed[1].bound.metric, "driving_score");
}

TEST(ExpectCheck, AnUnsetSideIsNotChecked) {
  ExpectBound b;  // min 0, max 1 as numbers, neither set
  b.metric = "driving_score";
  b.min = 0.9;
  b.max = 0.1;
  EXPECT_TRUE(MissedExpectations(kAggregate, {b}).empty());
}

TEST(ExpectCheck, AnAggregateWithoutTheMetricThrows) {
  const nlohmann::json partial = {{"driving_score", {{"mean", 0.5}}}};
  EXPECT_THROW(MissedExpectations(partial, {Min("route_completion", 0.5)}), nlohmann::json::exception);
}

}  // namespace
}  // namespace sd
