// Autopilot: the rule-based expert. Pure-pursuit path tracking on the route's dense
// waypoints; speed control to the lane limit and the curvature; stops at red and yellow
// lights at the stop line and at stop signs; keeps a time gap to the leader; yields to
// crossing traffic it would meet and to pedestrians stepping into its path; never stops
// inside a junction once it has entered it, nor on a pedestrian crossing: it waits before a
// junction or a crossing it cannot clear (a slow leader beyond it leaves too little room).
// Inside a junction it waits for crossing traffic where SUMO's own cars wait (the internal
// junction of a left turn), not wherever it noticed the conflict.
// Optional triangular perturbation of its actions (TriangularPerturbation, seeded by Reset).
// Each tick is a list of parts (Steer, then the speed limits of the road, the signals, the
// crossings, the actors and the keep-clear zones, then the speed controller).
#pragma once

#include <array>
#include <cstdint>

#include "rl/action_perturbation.hpp"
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
  double pass_margin = 0.3;          // m beside the ego kept to a standing pedestrian it passes
  double max_nudge = 0.5;            // m the ego shifts its line to pass one
  double vehicle_margin = 0.6;       // m around the ego's footprint on its path kept to a slow vehicle
  double kerb_watch = 3.5;           // m around a junction's crossings watched before entering it
  double hard_decel = 5.0;           // m/s^2: a stop needing more is not attempted before a crossing
  double queue_speed = 2.0;          // m/s: a leader slower than this is a queue to keep clear of
  // Triangular perturbation of the returned actions (off by default).
  PerturbationConfig perturbation{.enabled = false};
};

class Autopilot final : public Agent {
 public:
  explicit Autopilot(AutopilotConfig config = {}) : config_(config), perturbation_(config.perturbation) {}
  void Reset(std::uint64_t seed) override;
  // ROACH action (acc, steer) for the env's current state.
  std::array<double, 2> Act(const DrivingEnv& env) override;
  double target_speed() const { return target_speed_; }  // m/s, last decision
  // What limited the last target speed (speed_limit, red_light, leader, yield_vehicle, ...).
  const char* reason() const { return reason_; }
  // The perturbation applied to the last action (None when off or idle).
  PerturbationKind perturbation() const { return perturbation_.active(); }

 private:
  struct Tick;                                               // one decision's shared quantities (autopilot.cpp)
  double Steer(const DrivingEnv& env, const Tick& t) const;  // after the limits (uses the nudge)
  void LimitToRoad(Tick& t) const;
  void LimitToSignals(Tick& t) const;
  void LimitToCrossings(Tick& t) const;
  void LimitToActors(Tick& t) const;
  bool InPathAhead(Tick& t, const Actor& a, const Polyline& path, double path_length) const;
  void YieldToPredicted(Tick& t, const Actor& a, const Polyline& path, double path_length) const;
  double Corridor(const Tick& t, const Actor& a) const;
  bool PassBeside(Tick& t, double lateral, double path_offset) const;
  bool BlocksPath(Tick& t, const Actor& a) const;
  void KeepZonesClear(Tick& t) const;
  double SpeedControl(double target, double v) const;

  AutopilotConfig config_;
  TriangularPerturbation perturbation_;
  double target_speed_ = 0;
  const char* reason_ = "free";
  // Pedestrian crossings the current route passes over, found once per route.
  struct RouteCrossing {
    double s_in = 0, s_out = 0;        // route arc length where the path enters and leaves it, m
                                       // (its width plus 0.5 m each side)
    double foot_in = 0, foot_out = 0;  // route s of its painted edges, m
    Vec2 a{0, 0}, b{0, 0};             // crossing centreline ends, m
    double half_width = 2;             // m
    double path_at = 0;                // m from a along the crossing where the route crosses it
  };
  void FindCrossings(const RoadMap& map, const Route& route);
  enum class CrossingUse { None, Nearing, On };
  // Pedestrians against the ego's passage over crossing c: one in the ego's path on it
  // (On), or one that reaches the path before the ego has cleared the crossing (Nearing).
  CrossingUse Pedestrians(const RouteCrossing& c, const Tick& t, double kerb) const;
  const Route* crossings_route_ = nullptr;
  double crossings_route_length_ = -1;
  std::vector<RouteCrossing> crossings_;
  // The route's waypoints with corners tighter than the ego's turning circle rounded: the
  // path the ego steers along and checks for actors (see core/feasible_path.hpp).
  std::vector<RouteWaypoint> path_;
};

}  // namespace sd
