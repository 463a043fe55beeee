#include "core/collision_registry.hpp"

#include <algorithm>

namespace sd {

void CollisionRegistry::Reset() {
  places_.clear();
  last_id_ = -1;
  last_time_ = 0;
}

void CollisionRegistry::Forget(Vec2 ego, double t) {
  const double r2 = rules_.max_area * rules_.max_area;
  std::erase_if(places_, [&](const Vec2& p) { return (p - ego).squaredNorm() > r2; });
  if (last_id_ >= 0 && t - last_time_ > rules_.id_memory) last_id_ = -1;
}

bool CollisionRegistry::Register(int uid, Vec2 ego, double t) {
  if (uid == last_id_) return false;
  const double r2 = rules_.min_area * rules_.min_area;
  if (std::any_of(places_.begin(), places_.end(), [&](const Vec2& p) { return (p - ego).squaredNorm() <= r2; }))
    return false;
  places_.push_back(ego);
  last_id_ = uid;
  last_time_ = t;
  return true;
}

}  // namespace sd
