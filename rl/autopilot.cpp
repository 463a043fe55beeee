#include "rl/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/feasible_path.hpp"

namespace sd {
namespace {

// m the front may already be past an internal junction (see Tick::wait_point) for the ego to
// still wait there: it then holds where it stands.
constexpr double kWaitOvershoot = 2.0;

// The path the ego can drive: right-turn corners rounded to 1.2 times its turning radius
// (rear axle). Left turns are left as SUMO draws them: cutting one moves the ego towards the
// oncoming lanes, where its checks then see conflicts (dense town01's left turns found no gap).
FeasiblePathConfig PathConfig(const VehicleParams& vp) {
  FeasiblePathConfig c;
  c.min_radius = 1.2 * vp.wheelbase / std::tan(vp.max_steer);
  c.turn_side = -1;  // right-hand traffic: the tight corners are the right turns
  return c;
}

// Speed from which the car can stop within `d` metres at `decel`.
double StopSpeed(double d, double decel) { return d <= 0 ? 0.0 : std::sqrt(2.0 * decel * d); }

// Where vehicle `a` (box centre) will be after driving `d` metres: along its lane and, inside
// a junction, along the internal lane it is on and the lane after it (a junction's internal
// lanes lead one way only); past a lane whose next link is unknown, straight on.
Vec2 PredictCentre(const RoadMap& map, const Actor& a, double d) {
  const Vec2 heading(std::cos(a.yaw), std::sin(a.yaw));
  if (a.lane < 0 || a.lane >= static_cast<int>(map.lanes.size())) return a.center + heading * d;
  int lane = a.lane;
  double s = a.lane_s + d;  // of the front bumper
  for (int hop = 0; hop < 3; ++hop) {
    const Lane& l = map.lanes[lane];
    if (s <= l.length || !l.internal || l.out.empty()) break;
    s -= l.length;
    lane = l.out.front().via_lane >= 0 ? l.out.front().via_lane : l.out.front().to_lane;
  }
  const Lane& l = map.lanes[lane];
  const double len = PolylineLength(l.shape);
  const Pose2 at = PoseAtArcLength(l.shape, std::min(s * len / std::max(1e-6, l.length), len));
  const Vec2 dir(std::cos(at.yaw), std::sin(at.yaw));
  const Vec2 front = at.position() + dir * std::max(0.0, s * len / std::max(1e-6, l.length) - len);
  return front - dir * (0.5 * a.length);
}

// Vehicle `a`'s box after driving `d` metres (PredictCentre), headed along its next half metre.
OrientedBox PredictBox(const RoadMap& map, const Actor& a, double d) {
  const Vec2 c = PredictCentre(map, a, d), dir = PredictCentre(map, a, d + 0.5) - c;
  const double yaw = dir.norm() > 1e-6 ? std::atan2(dir.y(), dir.x()) : a.yaw;
  return {c, yaw, 0.5 * a.length, 0.5 * a.width};
}

// Index of the first of `wps` (non-empty, ordered by s) at or after route s `s`; the last one
// when `s` lies beyond them all.
int WaypointIndexAt(const std::vector<RouteWaypoint>& wps, double s) {
  const auto it = std::lower_bound(wps.begin(), wps.end(), s, [](const RouteWaypoint& w, double x) { return w.s < x; });
  return std::clamp(static_cast<int>(it - wps.begin()), 0, static_cast<int>(wps.size()) - 1);
}

// Where (m from its first point) a crossing's centreline meets the route at route s `s`.
double PathAt(const Route& route, const Polyline& crossing, double s) {
  return ProjectOntoPolyline(crossing, route.waypoints[WaypointIndexAt(route.waypoints, s)].position).s;
}

// Whether a pedestrian at (along, across) in a crossing's frame, walking straight on at
// (v_along, v_across) m/s, is inside the passage |along - centre| < reach, |across| < half
// at some time within `horizon` s (the slab test of a ray against a box).
bool WalksInto(Vec2 at, Vec2 vel, double centre, double reach, double half, double horizon) {
  double lo = 0, hi = horizon;
  const auto slab = [&](double x, double vx, double a, double b) {
    if (std::abs(vx) < 1e-9) {
      if (x <= a || x >= b) hi = -1;
      return;
    }
    const double t1 = (a - x) / vx, t2 = (b - x) / vx;
    lo = std::max(lo, std::min(t1, t2));
    hi = std::min(hi, std::max(t1, t2));
  };
  slab(at.x(), vel.x(), centre - reach, centre + reach);
  slab(at.y(), vel.y(), -half, half);
  return lo < hi;
}

// m vehicle `a` drives in `dt` s, accelerating at `accel` m/s^2, at most 14 m/s on average.
double Travel(const Actor& a, double accel, double dt) {
  return std::min(a.speed * dt + 0.5 * accel * dt * dt, 14.0 * dt);
}

// Time (s) to drive d metres from speed v, accelerating at a (m/s^2).
double TimeToDrive(double d, double v, double a) { return d <= 0 ? 0.0 : (std::sqrt(v * v + 2 * a * d) - v) / a; }

}  // namespace

void Autopilot::FindCrossings(const RoadMap& map, const Route& route) {
  crossings_.clear();
  crossings_route_ = &route;
  crossings_route_length_ = route.length;
  Bounds rb;
  rb.min = rb.max = route.waypoints.front().position;
  for (const auto& w : route.waypoints) rb.Extend(w.position);
  for (const Crossing& c : map.crossings) {
    if (c.shape.size() < 2) continue;
    Bounds cb = Bounds::Of(c.shape);
    cb.min -= Vec2(c.width, c.width);
    cb.max += Vec2(c.width, c.width);
    if (!cb.Intersects(rb)) continue;
    RouteCrossing rc;
    rc.a = c.shape.front();
    rc.b = c.shape.back();
    rc.half_width = 0.5 * c.width;
    const double len = PolylineLength(c.shape);
    bool inside = false, on = false;
    for (const auto& w : route.waypoints) {
      const PolylineProjection pr = ProjectOntoPolyline(c.shape, w.position);
      const bool in = pr.distance() < rc.half_width + 0.5 && pr.s > 0.0 && pr.s < len;
      const bool foot = pr.distance() < rc.half_width && pr.s > 0.0 && pr.s < len;
      if (in && !inside) rc.s_in = w.s;
      if (foot && !on) rc.foot_in = w.s - 0.5;  // half a waypoint spacing: the edge lies between
      if (!foot && on) rc.foot_out = w.s - 0.5;
      if (!in && inside) {
        rc.s_out = w.s;
        rc.path_at = PathAt(route, c.shape, 0.5 * (rc.foot_in + rc.foot_out));
        crossings_.push_back(rc);
      }
      inside = in;
      on = foot;
    }
  }
  std::sort(crossings_.begin(), crossings_.end(),
            [](const RouteCrossing& x, const RouteCrossing& y) { return x.s_in < y.s_in; });
}

void Autopilot::Reset(std::uint64_t seed) {
  perturbation_.Reset(seed ^ 0xa070b11e7ULL);
  target_speed_ = 0;
  crossings_route_ = nullptr;
  crossings_.clear();
  path_.clear();
}

// The quantities one decision shares between its parts, and the speed limit they lower.
struct Autopilot::Tick {
  const WorldState& world;
  const EgoState& ego;
  const Route& route;
  const RoadMap& map;
  const EpisodeMonitor& monitor;
  const AutopilotConfig& config;
  const std::vector<RouteWaypoint>& wps;
  int n = 0, idx = 0;  // waypoints, nearest waypoint
  double v = 0;        // m/s
  double half = 0;     // m, half the ego's length
  double ego_s = 0;    // m along the route, box centre
  double front_s = 0;  // m along the route, front bumper
  int front_k = 0;     // the waypoint at (or just behind) the front bumper
  bool in_junction = false;
  // The next junction along the route (route s, m): its entry line and its exit; -1 none
  // (junction_in is -1 too once the front is inside it).
  double junction_in = -1, junction_out = -1;
  // Route s where the junction's first internal lane meets a second one: SUMO's internal
  // junction, where its own left-turners wait for oncoming traffic. Set only while the front
  // is inside that junction and before the point (or past it by less than kWaitOvershoot);
  // else -1.
  double wait_point = -1;
  bool clearing_signal = false;  // front over a signal's line that is no longer green
  // The nearest vehicle in the path ahead: route s of its rear (m) and its speed along us.
  double leader_rear_s = std::numeric_limits<double>::infinity();
  double leader_speed = 0;
  double vmax = 0;  // m/s, the lowest limit so far
  const char* reason = "free";
  double nudge = 0;  // m, + = left: lateral shift of the steering target around a standing pedestrian
  const std::vector<RouteCrossing>* crossings = nullptr;  // of this route, by s_in

  Tick(const DrivingEnv& env, const AutopilotConfig& c, const std::vector<RouteWaypoint>& path)
      : world(env.world()),
        ego(world.ego),
        route(env.route()),
        map(env.map()),
        monitor(env.monitor()),
        config(c),
        wps(path),
        n(static_cast<int>(wps.size())),
        idx(monitor.progress().index),
        v(ego.speed()),
        half(0.5 * ego.length),
        ego_s(monitor.progress().s),
        front_s(ego_s + half),
        vmax(c.max_speed) {
    const auto after =
        std::upper_bound(wps.begin(), wps.end(), front_s, [](double s, const RouteWaypoint& w) { return s < w.s; });
    front_k = std::clamp(static_cast<int>(after - wps.begin()) - 1, 0, n - 1);
    in_junction = map.lanes[wps[front_k].lane].internal;
    FindNextJunction();
  }
  void FindNextJunction() {
    for (int k = front_k; k < n && wps[k].s - front_s < 60.0; ++k) {
      const bool internal = map.lanes[wps[k].lane].internal;
      if (internal && junction_in < 0) junction_in = EntryLine(k);
      if (!internal && junction_in >= 0) {
        junction_out = wps[k].s;
        break;
      }
    }
    if (in_junction) junction_in = -1;  // already inside: no waiting at its entry
    FindWaitPoint();
  }
  void FindWaitPoint() {
    for (int k = std::max(1, front_k - 5); k < n && wps[k].s - front_s < 30.0; ++k) {
      const bool inside = map.lanes[wps[k].lane].internal, before = map.lanes[wps[k - 1].lane].internal;
      if (!inside && wps[k].s > front_s) return;  // out of the junction
      if (inside && before && wps[k].lane != wps[k - 1].lane && wps[k].s > front_s - kWaitOvershoot) {
        wait_point = wps[k - 1].s + 0.5 * (wps[k].s - wps[k - 1].s);
        return;
      }
    }
  }
  // Route s of the line where the junction whose first internal waypoint is k begins: the
  // stop line there if the route has one, else the last waypoint before it (never past it).
  double EntryLine(int k) const {
    const double before = k > 0 ? wps[k - 1].s : wps[k].s;
    for (const RouteStop& stop : route.stops)
      if (stop.s >= before && stop.s <= wps[k].s) return stop.s;
    return before;
  }
  // The path's waypoint at (or just after) route s `s`.
  const RouteWaypoint& WaypointAt(double s) const { return wps[WaypointIndexAt(wps, s)]; }
  // m the driven path lies left of the route's centreline at route s `s` (rounded corners).
  double PathOffset(double s) const {
    const int k = WaypointIndexAt(wps, s);
    const RouteWaypoint& c = route.waypoints[std::min<std::size_t>(k, route.waypoints.size() - 1)];
    return (wps[k].position - c.position).dot(Vec2(-std::sin(c.yaw), std::cos(c.yaw)));
  }
  // m/s: the lowest speed the lane limits and the curvature allow from the front to route s `s`.
  double SlowestTo(double s) const {
    double slowest = config.max_speed;
    for (int k = front_k; k < n && wps[k].s <= s; ++k) slowest = std::min(slowest, LimitAt(k));
    return slowest;
  }
  // m/s at waypoint k: its lane's limit and the curvature (heading change over 4 m) allow.
  double LimitAt(int k) const {
    double limit = wps[k].speed_limit * config.speed_factor;
    if (k > 1 && k + 2 < n) {
      const double kappa = std::abs(WrapAngle(wps[k + 2].yaw - wps[k - 2].yaw)) / 4.0;
      if (kappa > 1e-3) limit = std::min(limit, std::sqrt(config.max_lateral_accel / kappa));
    }
    return limit;
  }
  void LimitBy(double v_allowed, const char* why) {
    if (v_allowed < vmax) {
      vmax = v_allowed;
      reason = why;
    }
  }
  // Stop the front bumper `d` metres ahead, less the stop margin.
  void StopAt(double d, const char* why) { LimitBy(StopSpeed(d - config.stop_margin, config.comfort_decel), why); }
  // Whether braking hard (config.hard_decel) still halts the front before route s `s`.
  bool CanStopBefore(double s) const { return s - front_s > v * v / (2 * config.hard_decel); }
  // Calls f(c) for each route crossing within 40 m ahead that the ego is not yet on and can
  // still stop before (hard braking).
  template <class F>
  void ForEachCrossingAhead(F f) const {
    for (const RouteCrossing& c : *crossings) {
      const double to_crossing = c.s_in - front_s;
      if (to_crossing < 0.3 || !CanStopBefore(c.s_in)) continue;  // on it, or committed
      if (to_crossing > 40.0) break;
      f(c);
    }
  }
  // The crossing the ego would overlap with its front stopped at route s `front`, or null.
  const RouteCrossing* CrossingUnder(double front) const {
    for (const RouteCrossing& c : *crossings)
      if (front > c.foot_in && front - ego.length < c.foot_out) return &c;
    return nullptr;
  }
  // The stop nearest `want` (front bumper, route s) that leaves the ego off every crossing:
  // first further back, while braking hard still reaches it, then further on, up to
  // `limit`; `want` itself when there is none.
  double StopOffCrossings(double want, double limit) const {
    const double reach = front_s + v * v / (2 * config.hard_decel);
    for (double p = want; p >= reach;) {
      const RouteCrossing* c = CrossingUnder(p);
      if (!c) return p;
      p = c->foot_in - 0.2;
    }
    for (double p = want; p <= limit;) {
      const RouteCrossing* c = CrossingUnder(p);
      if (!c) return p;
      p = c->foot_out + ego.length + 0.2;
    }
    return want;
  }
  // Whether vehicle `a`'s predicted sweep over `horizon` s comes within config.vehicle_margin
  // of the ego halted with its front at route s `halt_front`.
  bool SweepCovers(const Actor& a, double accel, double horizon, double halt_front) const {
    const RouteWaypoint& at = WaypointAt(halt_front - half);
    const double m = config.vehicle_margin;
    const OrientedBox halted{at.position, at.yaw, half + m, 0.5 * ego.width + m};
    for (double dt = 0.0; dt <= horizon; dt += 0.25)
      if (BoxesOverlap(halted, PredictBox(map, a, Travel(a, accel, dt)))) return true;
    return false;
  }
  // Inside a junction away from SUMO's waiting place, a vehicle joining the ego's path (headed
  // along it where it meets it: it turns into the ego's exit behind or beside the ego) whose
  // predicted sweep covers where a yield would halt the ego: stopping there leaves the ego in
  // its way (SUMO's car does not brake for it), so the ego goes on and the car follows. On
  // town02_test_00 seed 1 the ego stopped 2 m before its left turn's exit for a car turning
  // right into the same exit behind it, which drove into the ego's rear (at 196.5 s).
  bool JoinsThroughHalt(const Actor& a, double accel, double horizon, double conflict_dt,
                        double conflict_route_s) const {
    if (!in_junction || wait_point >= 0) return false;
    const double heading = PredictBox(map, a, Travel(a, accel, conflict_dt)).yaw;
    if (std::abs(WrapAngle(heading - WaypointAt(conflict_route_s).yaw)) > 0.6) return false;
    const double halt_front = std::max(front_s + v * v / (2 * config.hard_decel),
                                       conflict_route_s - 3.0 - config.stop_margin);  // YieldBefore's margin
    return SweepCovers(a, accel, horizon, halt_front);
  }
  // A conflict inside the junction ahead is waited out at its entry (the stop line), so the
  // ego never stands on a crossing or in the junction; otherwise just before the conflict,
  // moved off the crossings where it can be. A `soft` yield (a pedestrian that may step
  // into the path, room behind a queue) is given up when the only stop left is on a
  // crossing: the ego clears the crossing instead.
  void YieldBefore(double conflict_route_s, double margin, const char* why, bool soft = false, bool vehicle = false) {
    if (junction_in < 0 && !soft && wait_point >= 0 && conflict_route_s > wait_point) {
      // Past the point and unable to halt clear of a vehicle's path even braking hard: a
      // stop now would leave the front in that path, so clear it instead.
      const double halt_front = front_s + v * v / (2 * config.hard_decel);
      if (vehicle && wait_point < front_s && halt_front > conflict_route_s - margin) return;
      StopAt(wait_point - front_s, why);  // front the stop margin before SUMO's own waiting place
      return;
    }
    if (junction_in >= 0 && conflict_route_s >= junction_in - 1.0 && conflict_route_s <= junction_out + 3.0) {
      StopAt(junction_in - front_s, why);  // the stop margin before its line
      return;
    }
    const double stop_front = StopOffCrossings(conflict_route_s - margin - config.stop_margin, conflict_route_s - 0.3);
    if (soft && CrossingUnder(std::max(stop_front, front_s))) return;
    StopAt(stop_front - front_s + config.stop_margin, why);
  }
};

std::array<double, 2> Autopilot::Act(const DrivingEnv& env) {
  const Route& route = env.route();
  if (crossings_route_ != &route || crossings_route_length_ != route.length) {
    FindCrossings(env.map(), route);
    path_ = FeasiblePath(route.waypoints, PathConfig(env.config().vehicle));
  }
  Tick t(env, config_, path_);
  t.crossings = &crossings_;
  LimitToRoad(t);
  LimitToSignals(t);
  LimitToCrossings(t);
  LimitToActors(t);
  KeepZonesClear(t);
  const double steer = Steer(env, t);
  reason_ = t.reason;
  target_speed_ = std::max(0.0, t.vmax);
  return perturbation_.Apply({SpeedControl(target_speed_, t.v), steer}, t.world.dt);
}

// Pure pursuit on a look-ahead point, from the rear axle (the kinematic bicycle's reference).
double Autopilot::Steer(const DrivingEnv& env, const Tick& t) const {
  const double ld =
      std::clamp(config_.lookahead_min + config_.lookahead_gain * t.v, config_.lookahead_min, config_.lookahead_max);
  const VehicleParams& vp = env.config().vehicle;
  const double rear_offset = vp.cg_to_box_center + (vp.wheelbase - vp.cg_to_front);
  const Pose2& pose = t.ego.pose;
  const Pose2 rear{pose.x - std::cos(pose.yaw) * rear_offset, pose.y - std::sin(pose.yaw) * rear_offset, pose.yaw};
  int look = t.idx;
  while (look + 1 < t.n && (t.wps[look].position - rear.position()).norm() < ld) ++look;
  const RouteWaypoint& w = t.wps[look];
  const Vec2 left(-std::sin(w.yaw), std::cos(w.yaw));
  const Vec2 target = ToFrame(rear, w.position + left * t.nudge);
  const double alpha = std::atan2(target.y(), std::max(0.1, target.x()));
  const double dist = std::max(1.0, target.norm());
  const double delta = std::atan(2.0 * vp.wheelbase * std::sin(alpha) / dist);
  return std::clamp(delta / vp.max_steer, -1.0, 1.0);
}

// The lane speed limits and the curvature ahead, reached at the comfortable deceleration.
void Autopilot::LimitToRoad(Tick& t) const {
  const double horizon = std::max(20.0, t.v * t.v / (2 * config_.comfort_decel) + 15.0);
  for (int k = t.idx; k < t.n && t.wps[k].s - t.ego_s < horizon; ++k) {
    const double d = std::max(0.0, t.wps[k].s - t.ego_s - 2.0);
    const double limit = t.LimitAt(k);
    t.LimitBy(std::sqrt(limit * limit + 2 * config_.comfort_decel * d), "speed_limit");
  }
}

// Traffic lights (stop at red; at yellow if it can be done comfortably) and stop signs.
void Autopilot::LimitToSignals(Tick& t) const {
  double light_d = 0;
  const int light = t.monitor.next_signal(&light_d);
  if (light >= 0 && light_d > -0.5 && light_d < 60.0) {
    const SignalState st = t.world.stop_lines[light];
    if (st == SignalState::Red) t.StopAt(light_d, "red_light");
    if (st == SignalState::Yellow && t.v * t.v / (2 * 4.5) < light_d + 0.5) t.StopAt(light_d, "yellow_light");
  }
  // Front over a signal's stop line, rear not yet, light no longer green: clear the line.
  t.clearing_signal =
      light >= 0 && light_d < 0 && light_d > -t.ego.length && t.world.stop_lines[light] != SignalState::Green;
  // Stop signs: come to a halt in the zone, wait, then proceed (yielding to the others).
  double sign_d = 0;
  if (t.monitor.next_stop_sign(&sign_d) >= 0 && sign_d > -1.0)
    t.StopAt(sign_d + config_.stop_margin - 0.5, "stop_sign");
}

// Pedestrians on (or stepping onto) a crossing ahead: wait before it (at the junction's
// entry when the crossing belongs to the junction ahead, watching its kerbs further out,
// since once inside the ego cannot wait without blocking the junction); once on it, or too
// close to stop before it, clear it (the corridor check still stops for a pedestrian right
// ahead). Inside a junction only pedestrians already on a crossing hold the ego.
void Autopilot::LimitToCrossings(Tick& t) const {
  t.ForEachCrossingAhead([&](const RouteCrossing& c) {
    const bool at_entry = t.junction_in >= 0 && t.junction_in - t.front_s < 15.0 && c.s_in <= t.junction_out + 3.0;
    const CrossingUse use = Pedestrians(c, t, at_entry ? config_.kerb_watch : 1.0);
    // Inside, a pedestrian about to step on holds the ego only while it can still stop
    // comfortably before the crossing.
    const bool early = t.v * t.v / (2 * config_.comfort_decel) < c.s_in - 2.0 - config_.stop_margin - t.front_s;
    if (use == CrossingUse::On || (use == CrossingUse::Nearing && (!t.in_junction || early)))
      t.YieldBefore(c.s_in, 2.0, "crossing", use != CrossingUse::On);
  });
}

Autopilot::CrossingUse Autopilot::Pedestrians(const RouteCrossing& c, const Tick& t, double kerb) const {
  const double len = (c.b - c.a).norm();
  if (len < 1e-6) return CrossingUse::None;
  const Vec2 u = (c.b - c.a) / len, across_dir(-u.y(), u.x());
  // The ego's passage: its width and a metre each side, around where the route crosses.
  const double reach = 0.5 * t.ego.width + 1.0;
  // Time until the ego's rear has left the crossing, accelerating at 2 m/s^2 but no faster
  // than the bends on the way allow (a right turn onto the crossing), plus half a second.
  const double clear_s = c.foot_out + t.ego.length;
  const double t_clear = std::max(TimeToDrive(clear_s - t.front_s, t.v, 2.0),
                                  (clear_s - t.front_s) / std::max(1.0, t.SlowestTo(clear_s))) +
                         0.5;
  CrossingUse use = CrossingUse::None;
  for (const Actor& a : t.world.actors) {
    if (a.kind != ActorKind::Pedestrian || (a.center - c.a).norm() > len + 40.0) continue;
    const Vec2 rel = a.center - c.a, vel = Vec2(std::cos(a.yaw), std::sin(a.yaw)) * a.speed;
    const Vec2 at(rel.dot(u), rel.dot(across_dir));  // along the crossing, across it
    const double along = at.x(), across = std::abs(at.y());
    // Walking straight into the passage before the ego has cleared it (along a kerb, say).
    if (a.speed > 0.2 && WalksInto(at, Vec2(vel.dot(u), vel.dot(across_dir)), c.path_at, reach, c.half_width, t_clear))
      use = CrossingUse::Nearing;
    if (across > c.half_width + kerb || along < -kerb || along > len + kerb) continue;
    const double gap = std::abs(along - c.path_at) - reach;  // m along the crossing to the passage
    if (gap <= 0) {
      if (across < c.half_width && along > 0.0 && along < len) return CrossingUse::On;
      if (a.speed > 0.05) use = CrossingUse::Nearing;  // stepping off the kerb where the ego passes
      continue;
    }
    const double v_along = vel.dot(u);
    const bool towards = (c.path_at - along) * v_along > 0;
    if (towards && gap / std::abs(v_along) < t_clear) use = CrossingUse::Nearing;
  }
  return use;
}

// Obstacles in the path (leader, stopped cars, pedestrians on it) and predicted conflicts.
void Autopilot::LimitToActors(Tick& t) const {
  const double look_s = std::max(30.0, t.v * config_.yield_horizon + 15.0);
  Polyline path;
  for (int k = t.idx; k < t.n && t.wps[k].s - t.ego_s < look_s; ++k) path.push_back(t.wps[k].position);
  if (path.size() < 2) return;
  const double path_length = PolylineLength(path);  // once per tick, not per actor and step
  for (const Actor& a : t.world.actors) {
    const Vec2 rel = ToFrame(t.ego.pose, a.center);
    if (rel.norm() > look_s + 10) continue;
    const double yaw_diff = std::abs(WrapAngle(a.yaw - t.ego.pose.yaw));
    // Behind the ego and going the same way: a follower, not our concern.
    if (rel.x() < -0.5 && yaw_diff < 0.6) continue;
    if (InPathAhead(t, a, path, path_length)) continue;
    if (a.kind == ActorKind::Vehicle && a.speed < config_.queue_speed && rel.norm() < 25.0 && BlocksPath(t, a))
      continue;
    YieldToPredicted(t, a, path, path_length);
  }
}

// A slow vehicle whose box reaches into the ego's swept path (one standing across a
// junction, say, its centre outside the corridor): stop before the contact, and count the
// contact as the leader's rear (for keeping zones clear). False when the path is free of it.
bool Autopilot::BlocksPath(Tick& t, const Actor& a) const {
  const OrientedBox other = a.Box();
  const double m = config_.vehicle_margin;
  // Boxes whose centres are further apart than their circumradii together cannot touch.
  const double reach = std::hypot(t.half + m, 0.5 * t.ego.width + m) + std::hypot(0.5 * a.length, 0.5 * a.width);
  for (int k = t.front_k; k < t.n && t.wps[k].s - t.ego_s < 20.0; ++k) {
    if ((t.wps[k].position - a.center).squaredNorm() > reach * reach) continue;
    const OrientedBox ego{t.wps[k].position, t.wps[k].yaw, t.half + m, 0.5 * t.ego.width + m};
    if (!BoxesOverlap(ego, other)) continue;
    const double travel = t.wps[k].s - t.ego_s;  // the ego's centre can move this far
    t.LimitBy(StopSpeed(travel - config_.stop_margin, config_.comfort_decel), "blocking_vehicle");
    t.leader_rear_s = std::min(t.leader_rear_s, t.wps[k].s + t.half);
    t.leader_speed = std::min(t.leader_speed, a.speed);
    return true;
  }
  return false;
}

// 1) An actor now in the corridor ahead: keep the gap to it (and remember the nearest
// vehicle as the leader). False when it is not in the corridor.
bool Autopilot::InPathAhead(Tick& t, const Actor& a, const Polyline& path, double path_length) const {
  const bool ped = a.kind == ActorKind::Pedestrian;
  const double a_half = ped ? 0.5 : 0.5 * a.length;
  const double yaw_diff = std::abs(WrapAngle(a.yaw - t.ego.pose.yaw));
  const PolylineProjection pr = ProjectOntoPolyline(path, a.center);
  const double ahead = t.wps[t.idx].s + pr.s - t.ego_s;
  // Standing pedestrians beside the path (kerbs, corners) are passed closely.
  const double corridor = Corridor(t, a);
  if (!(pr.distance() < corridor && ahead > 0 && pr.s > 1e-3 && pr.s < path_length - 1e-3)) return false;
  if (ped && a.speed < 0.2 && PassBeside(t, pr.lateral, t.PathOffset(t.ego_s + ahead))) return false;
  const double gap = ahead - t.half - a_half;
  const double lead_v = (!ped && yaw_diff < 0.8) ? a.speed : 0.0;
  const double desired = config_.min_gap + t.v * config_.time_gap;
  const char* what = ped ? "pedestrian_ahead" : "leader";
  t.LimitBy(std::sqrt(lead_v * lead_v + 2 * config_.comfort_decel * std::max(0.0, gap - desired)), what);
  if (gap < config_.min_gap) t.LimitBy(0.0, what);
  if (ped) t.YieldBefore(t.ego_s + ahead, 2.0, "pedestrian_ahead");
  if (!ped && t.ego_s + ahead - a_half < t.leader_rear_s) {
    t.leader_rear_s = t.ego_s + ahead - a_half;
    t.leader_speed = lead_v;
  }
  return true;
}

// A standing pedestrian `lateral` m beside the path (+ = left) is passed when the ego keeps
// config.pass_margin to it, shifting its line by at most config.max_nudge from the lane's
// centre to the other side (`path_offset`: where a rounded corner has moved the path from the
// centre, + = left; moving back is free). A shift the other way, for another pedestrian,
// makes it an obstacle.
bool Autopilot::PassBeside(Tick& t, double lateral, double path_offset) const {
  const double need = 0.5 * t.ego.width + 0.25 + config_.pass_margin;  // 0.25: a pedestrian's half size
  const double deficit = need - std::abs(lateral);
  if (deficit <= 0) return true;
  const double shift = lateral > 0 ? -deficit : deficit;
  const double back_to_centre = std::max(0.0, shift > 0 ? -path_offset : path_offset);
  if (deficit > config_.max_nudge + back_to_centre || std::abs(lateral) < 0.5 * t.ego.width) return false;
  if (t.nudge * shift < 0) return false;
  if (std::abs(shift) > std::abs(t.nudge)) t.nudge = shift;
  return true;
}

double Autopilot::Corridor(const Tick& t, const Actor& a) const {
  if (a.kind == ActorKind::Pedestrian) return 0.5 * t.ego.width + (a.speed < 0.2 ? 0.35 : 0.8);
  return config_.corridor_half_width + 0.5 * a.width;
}

// 2) An actor predicted to cross the path within the horizon: let it pass when it arrives
// first or about when the ego does.
void Autopilot::YieldToPredicted(Tick& t, const Actor& a, const Polyline& path, double path_length) const {
  const bool ped = a.kind == ActorKind::Pedestrian;
  if (a.speed < (ped ? 0.2 : 0.1)) return;
  if (!ped && t.clearing_signal) return;
  if (ped && t.in_junction) return;  // inside, pedestrians in the corridor still stop it; predictions do not
  // Cars that roll may be pulling away (e.g. from a light that just turned green):
  // predict with a gentle acceleration; pedestrians at constant speed.
  const double accel = ped ? 0.0 : 1.5;
  const Vec2 dir(std::cos(a.yaw), std::sin(a.yaw));
  const double ego_v = std::max(t.v, 3.0);
  // Inside a junction a moving ego looks less far ahead (it is committed). Standing there
  // away from SUMO's waiting place it starts again only into a full horizon's gap, timed by
  // when its rear clears the conflict (starting at 2 m/s^2), not creep on into the path of a
  // car just beyond the short horizon (town03_test_03 seed 2, 156-159 s). Only standing: held
  // so while creeping too (below 3 m/s), it waited in dense town02's junctions until they
  // locked up (town02_test_05 seed 0 ended in a timeout).
  const bool slow_inside = !ped && t.in_junction && t.wait_point < 0 && t.v < 0.5;
  const double horizon_t = t.in_junction && !ped && !slow_inside ? 0.6 * config_.yield_horizon : config_.yield_horizon;
  for (double dt = 0.5; dt <= horizon_t; dt += 0.5) {
    const double travel = Travel(a, accel, dt);
    const Vec2 p = ped ? Vec2(a.center + dir * travel) : PredictCentre(t.map, a, travel);
    const PolylineProjection q = ProjectOntoPolyline(path, p);
    if (q.distance() > (ped ? Corridor(t, a) : config_.yield_distance)) continue;
    if (q.s <= 1e-3 || q.s >= path_length - 1e-3) continue;
    const double conflict_s = t.wps[t.idx].s + q.s - t.ego_s;  // from the ego centre
    if (conflict_s < t.half) continue;                         // already beside us
    const double ego_t = slow_inside ? TimeToDrive(conflict_s + t.half, t.v, 2.0) : (conflict_s - t.half) / ego_v;
    if (ped || dt < ego_t + 1.5) {
      if (!ped && t.JoinsThroughHalt(a, accel, horizon_t, dt, t.ego_s + conflict_s)) return;
      t.YieldBefore(t.ego_s + conflict_s, ped ? 2.0 : 3.0, ped ? "yield_pedestrian" : "yield_vehicle", ped, !ped);
      return;
    }
  }
}

// Behind a slow leader, never stop in the junction ahead or on a crossing: wait before a
// zone when the room beyond it (leader's rear minus the zone's far end) cannot take the
// ego plus the standing gap.
void Autopilot::KeepZonesClear(Tick& t) const {
  if (t.leader_speed >= config_.queue_speed || !std::isfinite(t.leader_rear_s)) return;
  const double room = t.ego.length + config_.min_gap;
  if (t.junction_in >= 0 && t.junction_out >= 0 && t.leader_rear_s - t.junction_out < room &&
      t.CanStopBefore(t.junction_in))
    t.YieldBefore(t.junction_in, 0.0, "keep_clear", true);
  t.ForEachCrossingAhead([&](const RouteCrossing& c) {
    if (t.leader_rear_s - c.s_out < room) t.YieldBefore(c.s_in, 1.0, "keep_clear", true);
  });
}

double Autopilot::SpeedControl(double target, double v) const {
  if (target < 0.05 && v < 0.3) return -1.0;  // hold
  const double err = target - v;
  if (err >= 0) return std::clamp(config_.speed_kp * err + 0.15, 0.0, 1.0);
  return std::clamp(0.5 * err, -1.0, 0.0);
}

}  // namespace sd
