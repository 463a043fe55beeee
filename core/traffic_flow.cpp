#include "core/traffic_flow.hpp"

#include <algorithm>
#include <set>

namespace sd {
namespace {

constexpr double kHaltingSpeed = 0.1;  // m/s, SUMO_const_haltingSpeed
constexpr int kUnseen = -2;

double Ratio(double num, double den) { return den > 0 ? num / den : 0.0; }

}  // namespace

double TrafficFlowReport::mean_waiting_s() const { return Ratio(waiting_s, static_cast<double>(vehicles)); }
double TrafficFlowReport::mean_time_loss_s() const { return Ratio(time_loss_s, static_cast<double>(vehicles)); }
double TrafficFlowReport::passes_per_junction_hour() const {
  return Ratio(static_cast<double>(junction_passes), signalised_junctions * duration_s / 3600.0);
}

TrafficFlowReport SumFlowReports(const std::vector<TrafficFlowReport>& reports) {
  TrafficFlowReport sum;
  for (const TrafficFlowReport& r : reports) {
    if (!r.ran) continue;
    sum.ran = true;
    sum.vehicles += r.vehicles;
    sum.duration_s += r.duration_s;
    sum.waiting_s += r.waiting_s;
    sum.time_loss_s += r.time_loss_s;
    sum.junction_passes += r.junction_passes;
    sum.signalised_junctions = std::max(sum.signalised_junctions, r.signalised_junctions);
  }
  return sum;
}

TrafficFlow::TrafficFlow(const RoadMap& map) : map_(map), approach_junction_(map.lanes.size(), -1) {
  std::set<int> junctions;
  for (const StopLine& sl : map.stop_lines) {
    if (sl.control != LinkControl::Signal || sl.from_lane < 0) continue;
    const int j = map.edges[map.lanes[sl.from_lane].edge].to_junction;
    approach_junction_[sl.from_lane] = j;
    junctions.insert(j);
  }
  signalised_junctions_ = static_cast<int>(junctions.size());
  Reset();
}

void TrafficFlow::Reset() {
  r_ = {};
  r_.signalised_junctions = signalised_junctions_;
  prev_lane_.clear();
  last_time_loss_.clear();
  since_sample_ = 0;
}

void TrafficFlow::Update(const std::vector<BackgroundVehicle>& vehicles, double dt) {
  r_.duration_s += dt;
  since_sample_ += dt;
  if (vehicles.empty()) return;
  r_.ran = true;
  const double held = since_sample_;  // this sample stands for the time since the last one
  since_sample_ = 0;
  for (const BackgroundVehicle& v : vehicles) {
    if (v.uid < 0) continue;
    if (v.uid >= static_cast<int>(prev_lane_.size())) {
      prev_lane_.resize(v.uid + 1, kUnseen);
      last_time_loss_.resize(v.uid + 1, 0.0);
    }
    int& prev = prev_lane_[v.uid];
    if (prev == kUnseen) ++r_.vehicles;
    if (v.speed <= kHaltingSpeed) r_.waiting_s += held;
    last_time_loss_[v.uid] = v.time_loss;
    if (prev >= 0 && v.lane >= 0 && approach_junction_[prev] >= 0 && map_.lanes[v.lane].edge != map_.lanes[prev].edge)
      ++r_.junction_passes;
    prev = v.lane;
  }
}

TrafficFlowReport TrafficFlow::Report() const {
  TrafficFlowReport r = r_;
  for (double t : last_time_loss_) r.time_loss_s += t;
  return r;
}

}  // namespace sd
