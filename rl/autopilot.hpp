// Autopilot: the rule-based expert. Pure-pursuit path tracking on the route's dense
// waypoints; speed control to the lane limit and the curvature; stops at red and yellow
// lights at the stop line and at stop signs; keeps a time gap to the leader; yields to
// crossing traffic it would meet and to pedestrians stepping into its path; never stops
// inside a junction once it has entered it. Optional triangular perturbation of its
// actions (for data collection), drawn from its own seeded generator.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "rl/agent.hpp"
#include "rl/driving_env.hpp"

namespace sd {

struct AutopilotConfig {
  double lookahead_min = 2.5, lookahead_gain = 0.3, lookahead_max = 12.0;  // m, s, m
  double max_lateral_accel = 2.0;                                          // m/s^2 in curves
  double comfort_decel = 3.0;                                              // m/s^2 planned braking
  double time_gap = 1.2;                                                   // s to the leader
  double min_gap = 3.0;                                                    // m to the leader when stopped
  double stop_margin = 1.0;                                                // m before a stop line
  double corridor_half_width = 1.8;  // m: half width of the ego's path for obstacles
  double yield_horizon = 4.0;        // s over which crossing traffic is predicted
  double yield_distance = 3.0;       // m: predicted closer than this = conflict
  double speed_kp = 0.6;             // throttle per m/s of speed error
  double speed_factor = 1.0;         // x lane speed limit
  double max_speed = 13.9;           // m/s, absolute cap
  // Triangular perturbation (data collection).
  bool perturb = false;
  double perturb_probability = 0.02;  // per tick, start of a perturbation
  double perturb_steer = 0.3;         // peak steer offset
  double perturb_acc = 0.3;           // peak acc offset
  double perturb_duration = 2.0;      // s, ramp up then down
};

class Autopilot final : public Agent {
 public:
  explicit Autopilot(AutopilotConfig config = {}) : config_(config) {}
  void Reset(std::uint64_t seed) override;
  // ROACH action (acc, steer) for the env's current state.
  std::array<double, 2> Act(const DrivingEnv& env) override;
  double target_speed() const { return target_speed_; }  // m/s, last decision
  // What limited the last target speed (speed_limit, red_light, leader, yield_vehicle, ...).
  const char* reason() const { return reason_; }

 private:
  AutopilotConfig config_;
  std::mt19937_64 rng_;
  double target_speed_ = 0;
  const char* reason_ = "free";
  int perturb_tick_ = -1, perturb_len_ = 0;
  double perturb_sign_steer_ = 0, perturb_sign_acc_ = 0;
  // Pedestrian crossings the current route passes over, found once per route.
  struct RouteCrossing {
    double s_in = 0, s_out = 0;  // route arc length where the path enters and leaves it, m
    Vec2 a{0, 0}, b{0, 0};       // crossing centreline ends, m
    double half_width = 2;       // m
  };
  void FindCrossings(const RoadMap& map, const Route& route);
  const Route* crossings_route_ = nullptr;
  double crossings_route_length_ = -1;
  std::vector<RouteCrossing> crossings_;
};

}  // namespace sd
