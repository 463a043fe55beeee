#include "perception/target_tracker.hpp"

#include <algorithm>

namespace sd {

void TargetTracker::Reset() {
  next_ = -1;
  targets_ego_.fill(0.f);
}

void TargetTracker::Update(const Route* route, const Pose2& pose) {
  targets_ego_.fill(0.f);
  if (!route || route->targets.empty()) {
    next_ = -1;
    return;
  }
  const int n = static_cast<int>(route->targets.size());
  next_ = std::clamp(next_, 0, n - 1);
  const double r2 = reached_m_ * reached_m_;
  while (next_ < n - 1) {
    const Vec2 t = ToFrame(pose, route->targets[static_cast<std::size_t>(next_)].position);
    if (t.x() >= 0 && t.squaredNorm() > r2) break;
    ++next_;
  }
  for (int k = 0; k < kTrackedTargets; ++k) {
    const int i = std::min(next_ + k, n - 1);
    const Vec2 t = ToFrame(pose, route->targets[static_cast<std::size_t>(i)].position);
    targets_ego_[2 * k] = static_cast<float>(t.x());
    targets_ego_[2 * k + 1] = static_cast<float>(t.y());
  }
}

}  // namespace sd
