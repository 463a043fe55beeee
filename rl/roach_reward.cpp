#include "rl/roach_reward.hpp"

#include <algorithm>
#include <cmath>

#include "core/lane_locator.hpp"

namespace sd {

RewardTerms RoachReward(const RewardConfig& c, const WorldState& world, const EpisodeMonitor& monitor,
                        const EventList& events, double prev_steer, const LaneLocator* roads) {
  RewardTerms r;
  const EgoState& ego = world.ego;
  auto hazard_speed = [&](double d, double offset) {
    return c.max_speed * std::clamp(d - offset, 0.0, c.hazard_span) / c.hazard_span;
  };
  double v_des = c.max_speed;
  for (const Actor& a : world.actors) {
    const Vec2 rel = ToFrame(ego.pose, a.center);
    const double d = rel.norm();
    if (a.kind == ActorKind::Vehicle) {
      if (d < c.vehicle_range && rel.x() > 0 && std::abs(std::atan2(rel.y(), rel.x())) < c.vehicle_cone)
        v_des = std::min(v_des, hazard_speed(d, c.vehicle_offset));
    } else if (d < c.pedestrian_range && rel.x() > 0) {
      // Only pedestrians on the road (off the sidewalk) limit the speed.
      const bool on_road = !roads || roads->OnDrivableLane(a.center, ego.pose.yaw) ||
                           roads->OnDrivableLane(a.center, ego.pose.yaw + kPi);
      if (on_road) v_des = std::min(v_des, hazard_speed(d, c.pedestrian_offset));
    }
  }
  double light_d = 0;
  const int light = monitor.next_signal(&light_d);
  if (light >= 0 && light_d >= 0 && light_d < c.light_range) {
    const SignalState st = world.stop_lines[light];
    if (st == SignalState::Red || st == SignalState::Yellow)
      v_des = std::min(v_des, hazard_speed(light_d, c.light_offset));
  }
  double stop_d = 0;
  if (monitor.next_stop_sign(&stop_d) >= 0 && stop_d >= 0) v_des = std::min(v_des, hazard_speed(stop_d, c.stop_offset));
  r.desired_speed = v_des;
  const double v = ego.speed();
  r.speed = 1.0 - std::abs(v - v_des) / c.max_speed;
  r.position = -monitor.progress().distance() / 2.0;
  r.rotation = -std::abs(monitor.progress().heading_error);
  r.action = std::abs(ego.control.steer - prev_steer) > c.steer_change ? -c.action_penalty : 0.0;
  if (monitor.done()) {
    r.terminal = -1.0;
    for (const Event& e : events)
      if (e.type == EventType::CollisionVehicle || e.type == EventType::CollisionPedestrian ||
          e.type == EventType::RedLight || e.type == EventType::StopSign) {
        r.terminal -= v;
        break;
      }
    if (monitor.end() == EpisodeEnd::Completed) r.terminal = 0.0;
  }
  return r;
}

}  // namespace sd
