#include "core/episode_monitor.hpp"

#include <cmath>

#include "core/crossing_overlap.hpp"

namespace sd {

MonitorConfig DefaultLeaderboardMonitors() { return MonitorConfig{}; }

MonitorConfig DefaultTrainingMonitors() {
  MonitorConfig c;
  c.mode = "training";
  c.deviation_limit = 3.5;
  c.blocked_time = 90.0;
  c.end_on_collision = true;
  c.end_on_red_light = true;
  c.end_on_stop_sign = false;
  return c;
}

const char* EpisodeEndName(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::None:
      return "running";
    case EpisodeEnd::Completed:
      return "completed";
    case EpisodeEnd::Timeout:
      return "timeout";
    case EpisodeEnd::Blocked:
      return "blocked";
    case EpisodeEnd::Deviation:
      return "deviation";
    case EpisodeEnd::Collision:
      return "collision";
    case EpisodeEnd::RedLight:
      return "red_light";
    case EpisodeEnd::StopSign:
      return "stop_sign";
    case EpisodeEnd::NumericalError:
      return "numerical_error";
  }
  return "unknown";
}

EpisodeMonitor::EpisodeMonitor(std::shared_ptr<const TownModel> town, MonitorConfig config)
    : town_(std::move(town)), map_(town_->map), config_(std::move(config)), collisions_(config_.collisions) {}

void EpisodeMonitor::Reset(const Route& route, const WorldState& world) {
  route_ = &route;
  tracker_.Reset(route, world.ego.pose);
  tick_events_.clear();
  all_.clear();
  end_ = EpisodeEnd::None;
  collisions_.Reset();
  const double half = 0.5 * world.ego.length;
  prev_front_s_ = tracker_.progress().s + half;
  prev_rear_s_ = tracker_.progress().s - half;
  next_stop_ = 0;
  while (next_stop_ < route.stops.size() && route.stops[next_stop_].s < prev_rear_s_) ++next_stop_;
  stop_min_speed_ = 1e9;
  still_time_ = 0;
  outside_m_ = 0;
  outside_ = false;
  prev_lateral_ = std::abs(tracker_.progress().lateral);
  prev_pos_ = world.ego.pose.position();
  completed_ = false;
}

void EpisodeMonitor::Emit(EventType type, const WorldState& world, const Actor* actor, double value) {
  Event e{type, world.time(), world.ego.pose.x, world.ego.pose.y};
  e.value = value;
  if (actor) {
    e.actor = actor->uid;
    e.actor_id = actor->id;
    e.actor_type = actor->type;
  }
  e.ego_speed = world.ego.speed();
  e.on_crossing = OverlappedCrossing(map_, world.ego.Box()) >= 0;
  tick_events_.push_back(e);
  all_.push_back(e);
}

void EpisodeMonitor::ReportNumericalError(const WorldState& world) {
  tick_events_.clear();
  Emit(EventType::NumericalError, world);
  end_ = EpisodeEnd::NumericalError;
}

void EpisodeMonitor::CheckCollisions(const WorldState& world) {
  const OrientedBox ego_box = world.ego.Box();
  collisions_.Forget(ego_box.center, world.time());
  // Sensed actors first, then those only near enough to touch: a small sensing radius hides nothing.
  for (const std::vector<Actor>* actors : {&world.actors, &world.contact_actors}) {
    for (const Actor& a : *actors) {
      if ((a.center - ego_box.center).squaredNorm() > kContactCentreDistance * kContactCentreDistance) continue;
      if (!BoxesOverlap(ego_box, a.Box())) continue;
      if (!collisions_.Register(a.uid, ego_box.center, world.time())) continue;
      Emit(a.kind == ActorKind::Vehicle ? EventType::CollisionVehicle : EventType::CollisionPedestrian, world, &a);
      if (config_.end_on_collision) end_ = EpisodeEnd::Collision;
    }
  }
}

const EventList& EpisodeMonitor::Update(const WorldState& world) {
  tick_events_.clear();
  if (done()) return tick_events_;
  const RouteProgress& p = tracker_.Update(world.ego.pose);
  CheckCollisions(world);
  CheckStopLines(world, p);
  CheckOutsideLanes(world);
  if (CheckCompletion(world, p)) return tick_events_;
  CheckDeviation(world, p);
  CheckBlocked(world);
  CheckTimeout(world);
  return tick_events_;
}

// Stop lines along the route: red lights (rear crosses) and stop signs (front crosses).
void EpisodeMonitor::CheckStopLines(const WorldState& world, const RouteProgress& p) {
  const double half = 0.5 * world.ego.length;
  const bool near_route = p.distance() < 4.0;
  const double front_s = p.s + half, rear_s = p.s - half;
  while (near_route && next_stop_ < route_->stops.size()) {
    const RouteStop& stop = route_->stops[next_stop_];
    const StopLine& line = map_.stop_lines[stop.stop_line];
    const bool crossed =
        line.control == LinkControl::Signal ? CheckSignal(world, stop, rear_s) : CheckStopSign(world, stop, front_s);
    if (!crossed) break;
    ++next_stop_;
  }
  if (near_route) {
    prev_rear_s_ = rear_s;
    prev_front_s_ = front_s;
  }
}

bool EpisodeMonitor::CheckSignal(const WorldState& world, const RouteStop& stop, double rear_s) {
  if (rear_s < stop.s) return false;
  if (prev_rear_s_ < stop.s && world.stop_lines[stop.stop_line] == SignalState::Red) {
    Emit(EventType::RedLight, world);
    if (config_.end_on_red_light) end_ = EpisodeEnd::RedLight;
  }
  return true;
}

bool EpisodeMonitor::CheckStopSign(const WorldState& world, const RouteStop& stop, double front_s) {
  if (front_s < stop.s) {
    if (front_s > stop.s - config_.stop_zone_length) stop_min_speed_ = std::min(stop_min_speed_, world.ego.speed());
    return false;
  }
  if (stop_min_speed_ >= config_.stop_speed) {
    Emit(EventType::StopSign, world);
    if (config_.end_on_stop_sign) end_ = EpisodeEnd::StopSign;
  }
  stop_min_speed_ = 1e9;
  return true;
}

// Outside lanes (distance-weighted, CARLA's OutsideRouteLanesTest).
void EpisodeMonitor::CheckOutsideLanes(const WorldState& world) {
  const EgoState& ego = world.ego;
  const double moved = (ego.pose.position() - prev_pos_).norm();
  prev_pos_ = ego.pose.position();
  const bool on_lane = town_->lanes.OnDrivableLane(ego.pose.position(), ego.pose.yaw);
  if (!on_lane) {
    outside_m_ += moved;
    if (!outside_) Emit(EventType::OutsideLanes, world);
  }
  outside_ = !on_lane;
}

bool EpisodeMonitor::CheckCompletion(const WorldState& world, const RouteProgress& p) {
  const bool reached = p.completion > config_.completion_fraction && p.distance_to_goal < config_.completion_distance;
  if (!reached) return false;
  completed_ = true;
  Emit(EventType::RouteCompleted, world);
  if (!done()) end_ = EpisodeEnd::Completed;
  return true;
}

// Deviation: leaderboard > limit; training > limit and growing.
void EpisodeMonitor::CheckDeviation(const WorldState& world, const RouteProgress& p) {
  const double lat = p.distance();
  const bool growing = lat > prev_lateral_;
  prev_lateral_ = lat;
  if (lat > config_.deviation_limit && (config_.mode != "training" || growing) && !done()) {
    Emit(EventType::RouteDeviation, world, nullptr, lat);
    end_ = EpisodeEnd::Deviation;
  }
}

void EpisodeMonitor::CheckBlocked(const WorldState& world) {
  still_time_ = world.ego.speed() < config_.blocked_speed ? still_time_ + world.dt : 0.0;
  // Summed dt drifts (1800 x 0.1 = 179.99999999999406): allow a microsecond so 180 s is 180 s.
  if (still_time_ >= config_.blocked_time - 1e-6 && !done()) {
    Emit(EventType::Blocked, world);
    end_ = EpisodeEnd::Blocked;
  }
}

void EpisodeMonitor::CheckTimeout(const WorldState& world) {
  if (world.time() > config_.timeout_per_metre * route_->length + config_.timeout_base && !done()) {
    Emit(EventType::Timeout, world);
    end_ = EpisodeEnd::Timeout;
  }
}

double EpisodeMonitor::route_completion() const { return completed_ ? 1.0 : tracker_.progress().completion; }

double EpisodeMonitor::outside_fraction() const {
  return route_ && route_->length > 0 ? std::min(1.0, outside_m_ / route_->length) : 0.0;
}

int EpisodeMonitor::next_stop_sign(double* distance) const {
  for (std::size_t i = next_stop_; i < route_->stops.size(); ++i) {
    const StopLine& line = map_.stop_lines[route_->stops[i].stop_line];
    if (line.control == LinkControl::Signal) continue;
    // Satisfied once the ego has stopped inside this sign's zone.
    if (i == next_stop_ && stop_min_speed_ < config_.stop_speed) return -1;
    if (distance) *distance = route_->stops[i].s - prev_front_s_;
    return route_->stops[i].stop_line;
  }
  return -1;
}

int EpisodeMonitor::next_signal(double* distance) const {
  const double front_s = prev_front_s_;  // the ego's front bumper along the route, last update
  for (std::size_t i = next_stop_; i < route_->stops.size(); ++i) {
    const RouteStop& stop = route_->stops[i];
    if (map_.stop_lines[stop.stop_line].control != LinkControl::Signal) continue;
    if (distance) *distance = stop.s - front_s;
    return stop.stop_line;
  }
  return -1;
}

bool EpisodeMonitor::affected_by_red_light(const WorldState& world) const {
  double d = 0;
  const int line = next_signal(&d);
  if (line < 0 || d > config_.light_distance || d < -0.5 * world.ego.length) return false;
  const SignalState st = world.stop_lines[line];
  return st == SignalState::Red || st == SignalState::Yellow;
}

}  // namespace sd
