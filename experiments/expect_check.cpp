#include "experiments/expect_check.hpp"

#include <cstdio>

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

}  // namespace sd
