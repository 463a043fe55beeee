// EpisodeMonitor: the per-tick checks of one episode (CARLA leaderboard / ROACH criteria):
// collisions with vehicles and pedestrians (oriented boxes, registered by the leaderboard's
// rules: CollisionRegistry), red-light runs (the ego's rear
// crosses a red stop line of its route), stop signs, driving outside lanes, route
// completion, route deviation, blocked and timeout. Each tick returns its events as a
// list; `done()` says whether the mode's termination rules end the episode.
#pragma once

#include <memory>
#include <string>

#include "core/collision_registry.hpp"
#include "core/infraction.hpp"
#include "core/route.hpp"
#include "core/route_tracker.hpp"
#include "core/town_model.hpp"
#include "core/world_state.hpp"

namespace sd {

// Both termination modes of SPEC.md; `Default...()` give the numbers.
struct MonitorConfig {
  std::string mode = "leaderboard";   // leaderboard | training
  double deviation_limit = 30.0;      // m (training: 3.5 m and growing)
  double blocked_speed = 0.1;         // m/s
  double blocked_time = 180.0;        // s (training: 90 s)
  double timeout_per_metre = 0.8;     // s per metre of route
  double timeout_base = 5.0;          // s
  double completion_fraction = 0.99;  // RC above this and
  double completion_distance = 10.0;  // within this of the goal (m) completes the route
  double stop_zone_length = 5.0;      // m before a stop sign's line
  double stop_speed = 0.1;            // m/s to satisfy a stop sign
  double light_distance = 18.0;       // m: "affected by a red light" range
  bool end_on_collision = false;      // training: true
  bool end_on_red_light = false;      // training: true
  bool end_on_stop_sign = false;
  CollisionRules collisions;  // leaderboard 1.0 registration (both modes)
};

MonitorConfig DefaultLeaderboardMonitors();
MonitorConfig DefaultTrainingMonitors();

enum class EpisodeEnd { None, Completed, Timeout, Blocked, Deviation, Collision, RedLight, StopSign, NumericalError };
const char* EpisodeEndName(EpisodeEnd end);

class EpisodeMonitor {
 public:
  // Keeps `town` (its map and lane index) for the monitor's life.
  EpisodeMonitor(std::shared_ptr<const TownModel> town, MonitorConfig config);

  void Reset(const Route& route, const WorldState& world);
  // Runs every check on this tick's world; returns this tick's events.
  const EventList& Update(const WorldState& world);
  // Marks a numerical failure of the dynamics (ends the episode).
  void ReportNumericalError(const WorldState& world);

  bool done() const { return end_ != EpisodeEnd::None; }
  EpisodeEnd end() const { return end_; }
  const EventList& all_events() const { return all_; }
  const RouteProgress& progress() const { return tracker_.progress(); }
  double route_completion() const;  // [0, 1], 1 once completed
  double outside_fraction() const;  // metres outside lanes / route length
  // Stop line index of the next stop sign the ego has not yet satisfied, -1 none.
  // `distance` (optional) gets the route distance from the front bumper to its line (m).
  int next_stop_sign(double* distance = nullptr) const;
  // The next signal on the route: stop line index (-1 none) and distance to it (m).
  int next_signal(double* distance) const;
  // SPEC.md: next route stop line red or yellow, within light_distance, not yet crossed.
  bool affected_by_red_light(const WorldState& world) const;
  const MonitorConfig& config() const { return config_; }

 private:
  // An event at the ego's place; `actor` (optional) is the other party of a collision.
  void Emit(EventType type, const WorldState& world, const Actor* actor = nullptr, double value = 0);
  // The monitors Update runs, in order.
  void CheckCollisions(const WorldState& world);
  void CheckStopLines(const WorldState& world, const RouteProgress& p);
  // One stop line of the route: false while the ego has not crossed it yet.
  bool CheckSignal(const WorldState& world, const RouteStop& stop, double rear_s);
  bool CheckStopSign(const WorldState& world, const RouteStop& stop, double front_s);
  void CheckOutsideLanes(const WorldState& world);
  // True when this tick completes the route (the later checks are skipped).
  bool CheckCompletion(const WorldState& world, const RouteProgress& p);
  void CheckDeviation(const WorldState& world, const RouteProgress& p);
  void CheckBlocked(const WorldState& world);
  void CheckTimeout(const WorldState& world);
  std::shared_ptr<const TownModel> town_;
  const RoadMap& map_;  // town_->map
  MonitorConfig config_;
  RouteTracker tracker_;
  const Route* route_ = nullptr;
  EventList tick_events_, all_;
  EpisodeEnd end_ = EpisodeEnd::None;
  CollisionRegistry collisions_;
  double prev_rear_s_ = 0, prev_front_s_ = 0;
  std::size_t next_stop_ = 0;    // index into route->stops of the first not yet crossed
  double stop_min_speed_ = 1e9;  // lowest speed in the current stop-sign zone
  double still_time_ = 0;        // s below blocked_speed
  double outside_m_ = 0;         // m driven outside lanes
  bool outside_ = false;
  double prev_lateral_ = 0;
  Vec2 prev_pos_{0, 0};
  bool completed_ = false;
};

}  // namespace sd
