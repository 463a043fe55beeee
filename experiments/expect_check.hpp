// The `expect:` check of `sumodrive batch`: which of a config's bounds on the mean scores a
// batch missed, and which per-episode bounds (`expect.episode:`) an episode missed. Pure: the
// caller prints and sets the exit status (batch_runner.cpp) and writes JUnit (junit_report.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"

namespace sd {

// A bound the batch missed and the mean it missed with.
struct MissedExpectation {
  ExpectBound bound;
  double mean = 0;  // the metric's mean over the batch's episodes
};

// The bounds of `expect`, in order, whose metric's mean in `aggregate` (BatchSummary::Aggregate:
// {"<metric>": {"mean": ...}, ...}) lies below a set min or above a set max. A bound on the
// boundary is met. Throws nlohmann::json::exception when `aggregate` lacks a bound's metric.
std::vector<MissedExpectation> MissedExpectations(const nlohmann::json& aggregate,
                                                  const std::vector<ExpectBound>& expect);

// "<metric> mean <mean, 3 decimals> is outside [<min>, <max>]", an unset side as "-".
std::string DescribeMiss(const MissedExpectation& miss);

// Per-episode count metrics: "collisions" (vehicle, pedestrian and layout) and every infraction
// key of a RouteScore ("red_light", "timeout", ...).
bool IsEpisodeCountMetric(const std::string& metric);
std::string EpisodeCountMetricNames();  // "collisions, blocked, ..." for messages

// The bounds of `expect` (expect.episode) that the episode `e` (as in summary.json's
// "episodes") misses; `mean` holds the episode's value. A crashed episode misses every bound.
std::vector<MissedExpectation> MissedEpisodeExpectations(const nlohmann::json& e,
                                                         const std::vector<ExpectBound>& expect);

// "<metric> <value> is outside [<min>, <max>]" for a per-episode miss.
std::string DescribeEpisodeMiss(const MissedExpectation& miss);

}  // namespace sd
