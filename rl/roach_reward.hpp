// ROACH's reward (SPEC.md "Reward and termination"): speed towards a hazard-limited
// desired speed, position and rotation to the route, an action-smoothness penalty, and a
// terminal term. Pure function of the tick's data.
#pragma once

#include "core/episode_monitor.hpp"
#include "core/world_state.hpp"

namespace sd {

struct RewardConfig {
  double max_speed = 6.0;    // m/s, v_des cap
  double hazard_span = 5.0;  // m over which a hazard's speed limit ramps to max
  double vehicle_offset = 8.0, vehicle_range = 9.5, vehicle_cone = 0.785398;  // m, m, rad (45 deg)
  double pedestrian_offset = 6.0, pedestrian_range = 9.5;                     // m
  double light_offset = 5.0, light_range = 18.0;                              // m
  double stop_offset = 5.0;                                                   // m
  double steer_change = 0.01;  // |delta steer| above which r_action = -0.1
  double action_penalty = 0.1;
};

struct RewardTerms {
  double desired_speed = 0;  // m/s
  double speed = 0, position = 0, rotation = 0, action = 0, terminal = 0;
  double total() const { return speed + position + rotation + action + terminal; }
};

class LaneLocator;

// `prev_steer`: the steer applied in the previous tick. `sidewalk`: tells whether a
// pedestrian stands on a walkable-only area (off the road); null counts all pedestrians.
RewardTerms RoachReward(const RewardConfig& config, const WorldState& world, const EpisodeMonitor& monitor,
                        const EventList& events, double prev_steer, const LaneLocator* roads);

}  // namespace sd
