// SignalMetrics: what a traffic-light study measures of one episode besides the driving
// score. Fed once per tick after the monitors (EpisodeMonitor::Update), it counts:
//   - red-light runs per km driven and per signalised stop line the ego's front passed;
//   - stop-line overshoot (m past the line of the front bumper) each time the ego comes to a
//     stop at a red or yellow light, and the time spent standing at red (s);
//   - dilemma-zone events: the ego's light turns yellow while it can neither stop before the
//     line at `comfort_decel` nor reach the line before the yellow ends (the light's shortest
//     yellow in the net x yellow_scale), and what it then did (stopped, crossed at yellow,
//     ran the red);
//   - the stop classifier's online confusion counts against the GT "affected by a red light"
//     per tick (AddClassifierTick, where the classifier runs);
//   - SUMO's side: the background traffic's waiting time, time loss and junction throughput
//     (core/traffic_flow.hpp), from WorldState::background.
// Distances in m along the route or driven, times in s, speeds in m/s.
#pragma once

#include <vector>

#include "core/episode_monitor.hpp"
#include "core/road_map.hpp"
#include "core/route.hpp"
#include "core/traffic_flow.hpp"
#include "core/world_state.hpp"

namespace sd {

struct SignalMetricsConfig {
  double comfort_decel = 3.0;  // m/s^2 (the autopilot's planned braking)
  double yellow_scale = 1.0;   // x the net's yellow durations (TrafficConfig::yellow_scale)
  double stop_speed = 0.1;     // m/s: below this the ego stands
};

struct SignalReport {
  double distance_m = 0;  // driven by the ego
  int signals_passed = 0;
  int red_runs = 0;
  double red_runs_per_km = 0, red_runs_per_signal = 0;
  int stops_at_red = 0;
  double overshoot_mean_m = 0, overshoot_max_m = 0;
  double stopped_at_red_s = 0;
  int dilemma_events = 0;
  int dilemma_stopped = 0, dilemma_cleared = 0, dilemma_ran_red = 0;
  long classifier_tp = 0, classifier_fp = 0, classifier_fn = 0, classifier_tn = 0;  // ticks
  bool classifier_ran = false;
  TrafficFlowReport traffic;  // the background traffic (SUMO's side)
  double precision() const;   // 0 when undefined
  double recall() const;
  double f1() const;
};

// Several episodes' reports as one: counts and times summed, the overshoot mean weighted by the
// stops at red and its max the largest, the rates derived from the sums as Report() does,
// the traffic side summed by SumFlowReports.
SignalReport SumReports(const std::vector<SignalReport>& reports);

class SignalMetrics {
 public:
  SignalMetrics(const RoadMap& map, SignalMetricsConfig config);
  void Reset(const Route& route, const WorldState& world);
  // After the monitor's Update of this tick, with this tick's events.
  void Update(const WorldState& world, const EpisodeMonitor& monitor, const EventList& events);
  // One tick of the stop classifier: its prediction and the GT.
  void AddClassifierTick(bool predicted, bool truth);
  SignalReport Report() const;

 private:
  double ShortestYellow(int stop_line) const;  // s, of the stop line's light
  void TrackStops(const WorldState& world, const EpisodeMonitor& monitor);
  void TrackDilemma(const WorldState& world, const EpisodeMonitor& monitor, bool red_run);

  const RoadMap& map_;
  SignalMetricsConfig config_;
  TrafficFlow flow_;
  const Route* route_ = nullptr;
  SignalReport r_;
  Vec2 prev_pos_{0, 0};
  double prev_front_s_ = 0;
  bool standing_ = false;
  std::vector<double> overshoots_;
  std::vector<SignalState> prev_states_;
  int dilemma_line_ = -1;  // stop line of the pending dilemma, -1 none
};

}  // namespace sd
