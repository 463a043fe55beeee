// CollisionRegistry: decides which ego contacts count as collisions, as the CARLA
// leaderboard 1.0 does (scenario_runner's `CollisionTest`, also ROACH's collision criterion).
// Every tick the ego overlaps an actor is a candidate contact; it registers as a new
// collision unless
//   - the actor is the last one registered and that was at most `id_memory` s ago, or
//   - the ego is within `min_area` m of a registered collision's place.
// A registered place is forgotten once the ego is more than `max_area` m from it. So one
// long contact is one collision, and a stop among several pedestrians is one, not six.
// Positions: the ego's box centre, map frame (m); times: s since episode start.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace sd {

// The leaderboard's constants (CollisionTest.MIN_AREA_OF_COLLISION, MAX_AREA_OF_COLLISION,
// MAX_ID_TIME).
struct CollisionRules {
  double min_area = 3.0;   // m: a contact this close to a registered collision is ignored
  double max_area = 5.0;   // m: a registered place is forgotten beyond this distance
  double id_memory = 5.0;  // s: the last collided actor is remembered this long
};

class CollisionRegistry {
 public:
  explicit CollisionRegistry(CollisionRules rules = {}) : rules_(rules) {}
  void Reset();
  // Once per tick, before the contacts: forgets far places and an expired actor id.
  void Forget(Vec2 ego, double t);
  // A contact with actor `uid` this tick; true when it registers as a new collision.
  bool Register(int uid, Vec2 ego, double t);

 private:
  CollisionRules rules_;
  std::vector<Vec2> places_;  // ego positions of the remembered collisions
  int last_id_ = -1;          // actor of the last registered collision, -1 none
  double last_time_ = 0;      // s, when it registered
};

}  // namespace sd
