#include "rl/autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace sd {
namespace {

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
    bool inside = false;
    for (const auto& w : route.waypoints) {
      const PolylineProjection pr = ProjectOntoPolyline(c.shape, w.position);
      const bool in = pr.distance() < rc.half_width + 0.5 && pr.s > 0.0 && pr.s < PolylineLength(c.shape);
      if (in && !inside) rc.s_in = w.s;
      if (!in && inside) {
        rc.s_out = w.s;
        crossings_.push_back(rc);
      }
      inside = in;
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
}

std::array<double, 2> Autopilot::Act(const DrivingEnv& env) {
  const WorldState& world = env.world();
  const EgoState& ego = world.ego;
  const Route& route = env.route();
  const RoadMap& map = env.map();
  const EpisodeMonitor& monitor = env.monitor();
  const auto& wps = route.waypoints;
  const int n = static_cast<int>(wps.size());
  const int idx = monitor.progress().index;
  const double v = ego.speed();
  const double half = 0.5 * ego.length;
  const double ego_s = monitor.progress().s;
  const double front_s = ego_s + half;

  // Lateral: pure pursuit on a look-ahead point.
  const double ld =
      std::clamp(config_.lookahead_min + config_.lookahead_gain * v, config_.lookahead_min, config_.lookahead_max);
  // Pure pursuit works from the rear axle (the kinematic bicycle's reference point).
  const VehicleParams& vp = env.config().vehicle;
  const double rear_offset = vp.cg_to_box_center + (vp.wheelbase - vp.cg_to_front);
  const Pose2 rear{ego.pose.x - std::cos(ego.pose.yaw) * rear_offset, ego.pose.y - std::sin(ego.pose.yaw) * rear_offset,
                   ego.pose.yaw};
  int look = idx;
  while (look + 1 < n && (wps[look].position - rear.position()).norm() < ld) ++look;
  const Vec2 target = ToFrame(rear, wps[look].position);
  const double alpha = std::atan2(target.y(), std::max(0.1, target.x()));
  const double dist = std::max(1.0, target.norm());
  const double delta = std::atan(2.0 * vp.wheelbase * std::sin(alpha) / dist);
  double steer = std::clamp(delta / vp.max_steer, -1.0, 1.0);

  // Longitudinal: the lowest of every limit ahead.
  double vmax = config_.max_speed;
  reason_ = "free";
  auto limit_by = [&](double v_allowed, const char* reason) {
    if (v_allowed < vmax) {
      vmax = v_allowed;
      reason_ = reason;
    }
  };
  const double horizon = std::max(20.0, v * v / (2 * config_.comfort_decel) + 15.0);
  for (int k = idx; k < n && wps[k].s - ego_s < horizon; ++k) {
    const double d = std::max(0.0, wps[k].s - ego_s - 2.0);
    double limit = wps[k].speed_limit * config_.speed_factor;
    if (k > 1 && k + 2 < n) {  // curvature from the heading change over 4 m
      const double dyaw = std::abs(WrapAngle(wps[k + 2].yaw - wps[k - 2].yaw));
      const double kappa = dyaw / 4.0;
      if (kappa > 1e-3) limit = std::min(limit, std::sqrt(config_.max_lateral_accel / kappa));
    }
    limit_by(std::sqrt(limit * limit + 2 * config_.comfort_decel * d), "speed_limit");
  }
  auto stop_at = [&](double d, const char* why) {
    limit_by(StopSpeed(d - config_.stop_margin, config_.comfort_decel), why);
  };
  const int front_k = std::min(n - 1, std::max(0, static_cast<int>(front_s)));
  const bool in_junction = map.lanes[wps[front_k].lane].internal;
  // The next junction along the route: [junction_in, junction_out] in route s (m).
  double junction_in = -1, junction_out = -1;
  for (int k = front_k; k < n && wps[k].s - front_s < 60.0; ++k) {
    const bool internal = map.lanes[wps[k].lane].internal;
    if (internal && junction_in < 0) junction_in = wps[k].s;
    if (!internal && junction_in >= 0) {
      junction_out = wps[k].s;
      break;
    }
  }
  if (in_junction) junction_in = -1;  // already inside: no waiting at its entry
  // A conflict inside the junction ahead is waited out at its entry (the stop line), so the
  // ego never stands on a crossing or in the junction; otherwise just before the conflict.
  auto yield_before = [&](double conflict_route_s, double margin, const char* why) {
    if (junction_in >= 0 && conflict_route_s >= junction_in - 1.0 && conflict_route_s <= junction_out + 3.0)
      stop_at(junction_in - front_s + config_.stop_margin - 0.5, why);
    else
      stop_at(conflict_route_s - front_s - margin, why);
  };

  // Traffic lights: stop at red; at yellow, stop if it can be done comfortably.
  double light_d = 0;
  const int light = monitor.next_signal(&light_d);
  if (light >= 0 && light_d > -0.5 && light_d < 60.0) {
    const SignalState st = world.stop_lines[light];
    if (st == SignalState::Red) stop_at(light_d, "red_light");
    if (st == SignalState::Yellow && v * v / (2 * 4.5) < light_d + 0.5) stop_at(light_d, "yellow_light");
  }
  // Front over a signal's stop line, rear not yet, light no longer green: clear the line.
  const bool clearing_signal =
      light >= 0 && light_d < 0 && light_d > -ego.length && world.stop_lines[light] != SignalState::Green;
  // Stop signs: come to a halt in the zone, wait, then proceed (yielding below).
  double sign_d = 0;
  if (monitor.next_stop_sign(&sign_d) >= 0 && sign_d > -1.0) {
    stop_at(sign_d + config_.stop_margin - 0.5, "stop_sign");
  }

  // Pedestrians on (or stepping onto) a crossing ahead: wait before it (at the junction's
  // entry when the crossing belongs to the junction ahead); once on it, clear it.
  if (crossings_route_ != &route || crossings_route_length_ != route.length) FindCrossings(map, route);
  for (const RouteCrossing& c : crossings_) {
    const double to_crossing = c.s_in - front_s;
    if (to_crossing < 0.3) continue;  // already on or past it
    if (to_crossing > 40.0) break;
    const Polyline line = {c.a, c.b};
    for (const Actor& a : world.actors) {
      if (a.kind != ActorKind::Pedestrian || (a.center - c.a).norm() > 40.0) continue;
      const PolylineProjection on = ProjectOntoPolyline(line, a.center);
      const double len = (c.b - c.a).norm();
      // On the crossing now (pedestrians waiting at either kerb do not count).
      bool conflict = on.s > 0.5 && on.s < len - 0.5 && on.distance() < c.half_width;
      // Walking at the kerb towards it (SUMO's pedestrians do not wait for the ego).
      conflict = conflict || (a.speed > 0.05 && on.s > -2.5 && on.s < len + 2.5 && on.distance() < c.half_width + 1.0);
      if (!conflict && a.speed > 0.2) {
        const Vec2 dir(std::cos(a.yaw), std::sin(a.yaw));
        for (double t = 0.5; t <= 4.0 && !conflict; t += 0.5) {
          const PolylineProjection q = ProjectOntoPolyline(line, a.center + dir * (a.speed * t));
          conflict = q.distance() < c.half_width && q.s > 0.0 && q.s < (c.b - c.a).norm();
        }
      }
      if (conflict) {
        yield_before(c.s_in, 2.0, "crossing");
        break;
      }
    }
  }

  // Obstacles in the path (leader, stopped cars, pedestrians on it) and predicted conflicts.
  const double look_s = std::max(30.0, v * config_.yield_horizon + 15.0);
  Polyline path;
  for (int k = idx; k < n && wps[k].s - ego_s < look_s; ++k) path.push_back(wps[k].position);
  if (path.size() >= 2) {
    const double path_length = PolylineLength(path);  // once per tick, not per actor and step
    for (const Actor& a : world.actors) {
      const Vec2 rel = ToFrame(ego.pose, a.center);
      if (rel.norm() > look_s + 10) continue;
      const bool ped = a.kind == ActorKind::Pedestrian;
      const double a_half = ped ? 0.5 : 0.5 * a.length;
      const double yaw_diff = std::abs(WrapAngle(a.yaw - ego.pose.yaw));
      // Behind the ego and going the same way: a follower, not our concern.
      if (rel.x() < -0.5 && yaw_diff < 0.6) continue;
      // 1) Now in the corridor ahead.
      const PolylineProjection pr = ProjectOntoPolyline(path, a.center);
      const double ahead = wps[idx].s + pr.s - ego_s;
      // Standing pedestrians beside the path (kerbs, corners) are passed closely.
      const double corridor =
          ped ? 0.5 * ego.width + (a.speed < 0.2 ? 0.35 : 0.8) : config_.corridor_half_width + 0.5 * a.width;
      if (pr.distance() < corridor && ahead > 0 && pr.s > 1e-3 && pr.s < path_length - 1e-3) {
        const double gap = ahead - half - a_half;
        const double lead_v = (!ped && yaw_diff < 0.8) ? a.speed : 0.0;
        const double desired = config_.min_gap + v * config_.time_gap;
        const char* what = ped ? "pedestrian_ahead" : "leader";
        limit_by(std::sqrt(lead_v * lead_v + 2 * config_.comfort_decel * std::max(0.0, gap - desired)), what);
        if (gap < config_.min_gap) limit_by(0.0, what);
        if (ped) yield_before(ego_s + ahead, 2.0, "pedestrian_ahead");
        continue;
      }
      // 2) Predicted to cross the path within the horizon.
      if (a.speed < (ped ? 0.2 : 0.1)) continue;
      if (!ped && clearing_signal) continue;
      // Cars that roll may be pulling away (e.g. from a light that just turned green):
      // predict with a gentle acceleration; pedestrians at constant speed.
      const double accel = ped ? 0.0 : 1.5;
      const Vec2 dir(std::cos(a.yaw), std::sin(a.yaw));
      const double ego_v = std::max(v, 3.0);
      const double horizon_t = in_junction && !ped ? 0.6 * config_.yield_horizon : config_.yield_horizon;
      for (double t = 0.5; t <= horizon_t; t += 0.5) {
        const double travel = std::min(a.speed * t + 0.5 * accel * t * t, 14.0 * t);
        const Vec2 p = ped ? Vec2(a.center + dir * travel) : PredictCentre(map, a, travel);
        const PolylineProjection q = ProjectOntoPolyline(path, p);
        if (q.distance() > (ped ? corridor : config_.yield_distance)) continue;
        if (q.s <= 1e-3 || q.s >= path_length - 1e-3) continue;
        const double conflict_s = wps[idx].s + q.s - ego_s;  // from the ego centre
        if (conflict_s < half) continue;                     // already beside us
        const double ego_t = (conflict_s - half) / ego_v;
        // The other arrives first or about the same time: let it pass.
        if (ped || t < ego_t + 1.5) {
          yield_before(ego_s + conflict_s, ped ? 2.0 : 3.0, ped ? "yield_pedestrian" : "yield_vehicle");
          break;
        }
      }
    }
  }

  // Speed controller.
  target_speed_ = std::max(0.0, vmax);
  const double err = target_speed_ - v;
  double acc;
  if (target_speed_ < 0.05 && v < 0.3) {
    acc = -1.0;  // hold
  } else if (err >= 0) {
    acc = std::clamp(config_.speed_kp * err + 0.15, 0.0, 1.0);
  } else {
    acc = std::clamp(0.5 * err, -1.0, 0.0);
  }

  return perturbation_.Apply({acc, steer}, world.dt);
}

}  // namespace sd
