// The `expect:` check of `sumodrive batch`: which of a config's bounds on the mean scores a
// batch missed. Pure: the caller prints and sets the exit status (batch_runner.cpp).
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

}  // namespace sd
