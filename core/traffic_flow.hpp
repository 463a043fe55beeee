// TrafficFlow: SUMO's side of a traffic-light study, what the ego and the signal programmes
// do to the background traffic over one episode. Fed once per tick with every background
// vehicle on the road (WorldState::background; the backend samples it once a second and
// leaves it empty between samples: a tick without vehicles is no sample), it sums:
//   - waiting time: s a vehicle stands (speed <= 0.1 m/s, SUMO's halting speed, as in its
//     tripinfo waitingTime), each sample counting for the time since the previous one, summed
//     over vehicles;
//   - time loss: SUMO's own per-vehicle time loss (driving below its allowed speed), the last
//     value each vehicle reported, summed over vehicles;
//   - junction passes: a vehicle leaving the approach lane of a signalised stop line into
//     another edge (the junction's internal lane or the next road) passes that junction once;
//   - the distinct vehicles seen and the episode's duration.
// Means are per vehicle seen (trips still running at the end count with what they had so far);
// throughput is vehicles per signalised junction of the net per hour. Times in s.
#pragma once

#include <vector>

#include "core/road_map.hpp"
#include "core/world_state.hpp"

namespace sd {

struct TrafficFlowReport {
  bool ran = false;                         // the backend reported background vehicles (false: old summaries)
  long vehicles = 0;                        // distinct background vehicles seen on the road
  double duration_s = 0;                    // s simulated
  double waiting_s = 0;                     // s, summed over vehicles
  double time_loss_s = 0;                   // s, summed over vehicles
  long junction_passes = 0;                 // vehicles x signalised junctions passed
  int signalised_junctions = 0;             // junctions of the net with a signalised stop line
  double mean_waiting_s() const;            // per vehicle seen, 0 when none
  double mean_time_loss_s() const;          // per vehicle seen, 0 when none
  double passes_per_junction_hour() const;  // vehicles / (junction h), 0 when undefined
};

// Several episodes as one: sums (signalised_junctions is the net's, the largest given).
TrafficFlowReport SumFlowReports(const std::vector<TrafficFlowReport>& reports);

class TrafficFlow {
 public:
  explicit TrafficFlow(const RoadMap& map);
  void Reset();
  // One tick of `dt` s with these vehicles (uids stable over the episode; empty: no sample).
  void Update(const std::vector<BackgroundVehicle>& vehicles, double dt);
  TrafficFlowReport Report() const;

 private:
  const RoadMap& map_;
  std::vector<int> approach_junction_;  // per lane: junction of its signalised stop line, -1 none
  int signalised_junctions_ = 0;
  TrafficFlowReport r_;
  std::vector<int> prev_lane_;          // per uid, -2 = not seen yet
  std::vector<double> last_time_loss_;  // per uid, s
  double since_sample_ = 0;             // s since the previous sample (or the reset)
};

}  // namespace sd
