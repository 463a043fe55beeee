// CARLA leaderboard 1.0 route scoring (DS = RC x IS) and the mean / std-over-groups
// aggregate. Penalty factors are per event; outside-lane driving scales IS by (1 - fraction).
#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sd {

namespace {
constexpr EventType kAllEvents[] = {
    EventType::CollisionVehicle, EventType::CollisionPedestrian, EventType::CollisionLayout, EventType::RedLight,
    EventType::StopSign,         EventType::OutsideLanes,        EventType::RouteDeviation,  EventType::Blocked,
    EventType::Timeout,          EventType::RouteCompleted,      EventType::NumericalError};

// Penalty factor of one event; 1 for events that end a route or are scored otherwise.
double Factor(EventType type, const PenaltyFactors& f) {
  switch (type) {
    case EventType::CollisionPedestrian:
      return f.collision_pedestrian;
    case EventType::CollisionVehicle:
      return f.collision_vehicle;
    case EventType::CollisionLayout:
      return f.collision_layout;
    case EventType::RedLight:
      return f.red_light;
    case EventType::StopSign:
      return f.stop_sign;
    default:
      return 1.0;
  }
}
}  // namespace

RouteScore ScoreRoute(const EventList& events, double route_completion, double outside_fraction,
                      const PenaltyFactors& factors) {
  RouteScore score;
  for (EventType t : kAllEvents) {
    if (t != EventType::RouteCompleted) score.infractions[EventName(t)] = 0;
  }
  double is = 1.0;
  for (const Event& e : events) {
    is *= Factor(e.type, factors);
    if (e.type != EventType::RouteCompleted) ++score.infractions[EventName(e.type)];
  }
  const double outside = std::isfinite(outside_fraction) ? std::clamp(outside_fraction, 0.0, 1.0) : 0.0;
  is *= std::max(0.0, 1.0 - outside);
  score.route_completion = std::isfinite(route_completion) ? std::clamp(route_completion, 0.0, 1.0) : 0.0;
  score.infraction_score = is;
  score.driving_score = score.route_completion * is;
  return score;
}

MeanStd MeanOverAllStdOverGroups(const std::vector<double>& values, const std::vector<int>& group) {
  MeanStd out;
  if (values.empty()) return out;
  double sum = 0;
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  std::map<int, std::pair<double, int>> per_group;  // id -> (sum, count); ordered: deterministic
  const std::size_t n = std::min(values.size(), group.size());
  for (std::size_t i = 0; i < n; ++i) {
    auto& g = per_group[group[i]];
    g.first += values[i];
    g.second += 1;
  }
  if (per_group.size() < 2) return out;
  double msum = 0;
  for (const auto& [id, g] : per_group) msum += g.first / g.second;
  const double gm = msum / static_cast<double>(per_group.size());
  double var = 0;
  for (const auto& [id, g] : per_group) {
    const double d = g.first / g.second - gm;
    var += d * d;
  }
  out.std = std::sqrt(var / static_cast<double>(per_group.size()));
  return out;
}

}  // namespace sd
