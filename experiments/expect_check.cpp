#include "experiments/expect_check.hpp"

#include <algorithm>
#include <cstdio>

#include "core/metrics.hpp"

namespace sd {

std::vector<MissedExpectation> MissedExpectations(const nlohmann::json& aggregate,
                                                  const std::vector<ExpectBound>& expect) {
  std::vector<MissedExpectation> missed;
  for (const ExpectBound& b : expect) {
    const double v = aggregate.at(b.metric).at("mean").get<double>();
    if ((b.has_min && v < b.min) || (b.has_max && v > b.max)) missed.push_back({b, v});
  }
  return missed;
}

std::string DescribeMiss(const MissedExpectation& miss) {
  const ExpectBound& b = miss.bound;
  const std::string lo = b.has_min ? std::to_string(b.min) : "-", hi = b.has_max ? std::to_string(b.max) : "-";
  char mean[64];
  std::snprintf(mean, sizeof(mean), "%.3f", miss.mean);
  return b.metric + " mean " + mean + " is outside [" + lo + ", " + hi + "]";
}

namespace {

// The infraction keys of a RouteScore (core/metrics.hpp), as summary.json writes them.
const std::vector<std::string>& InfractionKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [name, n] : ScoreRoute({}, 1.0, 0.0).infractions) k.push_back(name);
    return k;
  }();
  return keys;
}

double EpisodeValue(const nlohmann::json& e, const std::string& metric) {
  if (metric == "collisions") {
    double n = 0;
    for (const auto& [k, v] : e.at("infractions").items())
      if (k.rfind("collision_", 0) == 0) n += v.get<double>();
    return n;
  }
  if (e.contains(metric)) return e.at(metric).get<double>();
  return e.at("infractions").value(metric, 0.0);
}

std::string BoundsText(const ExpectBound& b) {
  char lo[32] = "-", hi[32] = "-";
  if (b.has_min) std::snprintf(lo, sizeof lo, "%g", b.min);
  if (b.has_max) std::snprintf(hi, sizeof hi, "%g", b.max);
  return std::string("[") + lo + ", " + hi + "]";
}

}  // namespace

bool IsEpisodeCountMetric(const std::string& metric) {
  const auto& k = InfractionKeys();
  return metric == "collisions" || std::find(k.begin(), k.end(), metric) != k.end();
}

std::string EpisodeCountMetricNames() {
  std::string names = "collisions";
  for (const std::string& k : InfractionKeys()) names += ", " + k;
  return names;
}

std::vector<MissedExpectation> MissedEpisodeExpectations(const nlohmann::json& e,
                                                         const std::vector<ExpectBound>& expect) {
  std::vector<MissedExpectation> missed;
  const bool crashed = e.contains("crash");
  for (const ExpectBound& b : expect) {
    const double v = EpisodeValue(e, b.metric);
    if (crashed || (b.has_min && v < b.min) || (b.has_max && v > b.max)) missed.push_back({b, v});
  }
  return missed;
}

std::string DescribeEpisodeMiss(const MissedExpectation& miss) {
  char v[32];
  std::snprintf(v, sizeof v, "%g", miss.mean);
  return miss.bound.metric + " " + v + " is outside " + BoundsText(miss.bound);
}

}  // namespace sd
