#include "core/signal_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sd {
namespace {

double Ratio(double num, double den) { return den > 0 ? num / den : 0.0; }

// The rates of `r` from its counts.
void DeriveRates(SignalReport& r) {
  r.red_runs_per_km = Ratio(r.red_runs, r.distance_m / 1000.0);
  r.red_runs_per_signal = Ratio(r.red_runs, r.signals_passed);
}

// Route s of stop line `sl` on the route, or NaN.
double StopS(const Route& route, int sl) {
  for (const RouteStop& stop : route.stops)
    if (stop.stop_line == sl) return stop.s;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double SignalReport::precision() const {
  return Ratio(static_cast<double>(classifier_tp), static_cast<double>(classifier_tp + classifier_fp));
}
double SignalReport::recall() const {
  return Ratio(static_cast<double>(classifier_tp), static_cast<double>(classifier_tp + classifier_fn));
}
double SignalReport::f1() const { return Ratio(2 * precision() * recall(), precision() + recall()); }

SignalMetrics::SignalMetrics(const RoadMap& map, SignalMetricsConfig config) : map_(map), config_(config), flow_(map) {}

void SignalMetrics::Reset(const Route& route, const WorldState& world) {
  route_ = &route;
  r_ = {};
  flow_.Reset();
  prev_pos_ = world.ego.pose.position();
  prev_front_s_ = -std::numeric_limits<double>::infinity();
  standing_ = false;
  overshoots_.clear();
  prev_states_ = world.stop_lines;
  dilemma_line_ = -1;
}

void SignalMetrics::Update(const WorldState& world, const EpisodeMonitor& monitor, const EventList& events) {
  r_.distance_m += (world.ego.pose.position() - prev_pos_).norm();
  prev_pos_ = world.ego.pose.position();
  const double front_s = monitor.progress().s + 0.5 * world.ego.length;
  for (const RouteStop& stop : route_->stops)
    if (map_.stop_lines[stop.stop_line].control == LinkControl::Signal && prev_front_s_ < stop.s && stop.s <= front_s)
      ++r_.signals_passed;
  prev_front_s_ = front_s;
  const bool red_run =
      std::any_of(events.begin(), events.end(), [](const Event& e) { return e.type == EventType::RedLight; });
  r_.red_runs += red_run;
  TrackStops(world, monitor);
  TrackDilemma(world, monitor, red_run);
  flow_.Update(world.background, world.dt);
  prev_states_ = world.stop_lines;
}

// Coming to a stop near a red or yellow line: how far past it the front stands.
void SignalMetrics::TrackStops(const WorldState& world, const EpisodeMonitor& monitor) {
  const bool standing = world.ego.speed() < config_.stop_speed;
  double d = 0;
  const int sl = monitor.next_signal(&d);
  if (standing && !standing_ && sl >= 0 && std::abs(d) < 15.0) {
    const SignalState st = world.stop_lines[sl];
    if (st == SignalState::Red || st == SignalState::Yellow) {
      ++r_.stops_at_red;
      overshoots_.push_back(std::max(0.0, -d));
    }
  }
  if (standing && monitor.affected_by_red_light(world)) r_.stopped_at_red_s += world.dt;
  standing_ = standing;
}

// A light turning yellow with the ego in its dilemma zone, and how that ended.
void SignalMetrics::TrackDilemma(const WorldState& world, const EpisodeMonitor& monitor, bool red_run) {
  const double v = world.ego.speed();
  if (dilemma_line_ >= 0) {
    const double rear_s = prev_front_s_ - world.ego.length;
    if (red_run) {
      ++r_.dilemma_ran_red;
      dilemma_line_ = -1;
    } else if (rear_s > StopS(*route_, dilemma_line_)) {
      ++r_.dilemma_cleared;
      dilemma_line_ = -1;
    } else if (v < config_.stop_speed) {
      ++r_.dilemma_stopped;
      dilemma_line_ = -1;
    }
    return;
  }
  double d = 0;
  const int sl = monitor.next_signal(&d);
  if (sl < 0 || d < 0 || sl >= static_cast<int>(prev_states_.size())) return;
  if (prev_states_[sl] != SignalState::Green || world.stop_lines[sl] != SignalState::Yellow) return;
  const bool can_stop = v * v / (2 * config_.comfort_decel) <= d;
  const bool can_reach = d <= v * ShortestYellow(sl);
  if (can_stop || can_reach) return;
  ++r_.dilemma_events;
  dilemma_line_ = sl;
}

double SignalMetrics::ShortestYellow(int stop_line) const {
  const StopLine& sl = map_.stop_lines[stop_line];
  double shortest = std::numeric_limits<double>::infinity();
  if (sl.tls >= 0 && sl.link_index >= 0)
    for (const SignalPhase& p : map_.traffic_lights[sl.tls].phases)
      if (sl.link_index < static_cast<int>(p.state.size()) &&
          (p.state[sl.link_index] == 'y' || p.state[sl.link_index] == 'Y'))
        shortest = std::min(shortest, p.duration);
  return (std::isfinite(shortest) ? shortest : 3.0) * config_.yellow_scale;
}

void SignalMetrics::AddClassifierTick(bool predicted, bool truth) {
  r_.classifier_ran = true;
  (predicted ? (truth ? r_.classifier_tp : r_.classifier_fp) : (truth ? r_.classifier_fn : r_.classifier_tn))++;
}

SignalReport SignalMetrics::Report() const {
  SignalReport r = r_;
  r.traffic = flow_.Report();
  DeriveRates(r);
  if (!overshoots_.empty()) {
    double sum = 0;
    for (double o : overshoots_) sum += o, r.overshoot_max_m = std::max(r.overshoot_max_m, o);
    r.overshoot_mean_m = sum / static_cast<double>(overshoots_.size());
  }
  return r;
}

SignalReport SumReports(const std::vector<SignalReport>& reports) {
  SignalReport sum;
  double overshoot_sum = 0;
  std::vector<TrafficFlowReport> flows;
  for (const SignalReport& r : reports) {
    flows.push_back(r.traffic);
    sum.distance_m += r.distance_m;
    sum.signals_passed += r.signals_passed;
    sum.red_runs += r.red_runs;
    sum.stops_at_red += r.stops_at_red;
    overshoot_sum += r.overshoot_mean_m * r.stops_at_red;
    sum.overshoot_max_m = std::max(sum.overshoot_max_m, r.overshoot_max_m);
    sum.stopped_at_red_s += r.stopped_at_red_s;
    sum.dilemma_events += r.dilemma_events;
    sum.dilemma_stopped += r.dilemma_stopped;
    sum.dilemma_cleared += r.dilemma_cleared;
    sum.dilemma_ran_red += r.dilemma_ran_red;
    sum.classifier_tp += r.classifier_tp, sum.classifier_fp += r.classifier_fp;
    sum.classifier_fn += r.classifier_fn, sum.classifier_tn += r.classifier_tn;
    sum.classifier_ran = sum.classifier_ran || r.classifier_ran;
  }
  sum.traffic = SumFlowReports(flows);
  sum.overshoot_mean_m = Ratio(overshoot_sum, sum.stops_at_red);
  DeriveRates(sum);
  return sum;
}

}  // namespace sd
