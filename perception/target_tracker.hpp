// TargetTracker: which GNSS target of the route (the leaderboard's global plan, map frame)
// comes next for an estimated ego pose, and the next kTrackedTargets targets in that pose's
// frame (x forward, y left, m): the route model's and the heatmap's input. The index only
// moves forward; it advances past every target that lies behind the estimated ego (x < 0 in
// its frame) or within reached_m of it, stopping at the last. (The dataset's labels move on
// once the ego's arc length passes the target's, i.e. about when x turns negative; the 3 m
// radius switches a little earlier, before the target slides under the car.) The targets from
// the next one on are padded with the last.
#pragma once

#include <array>

#include "core/geometry.hpp"
#include "core/route.hpp"

namespace sd {

constexpr int kTrackedTargets = 5;  // targets fed to the route model (Batch::target_ego)

class TargetTracker {
 public:
  explicit TargetTracker(double reached_m) : reached_m_(reached_m) {}

  // Episode start: no target yet, zero targets.
  void Reset();
  // Moves on along `route`'s targets for the estimated pose (map frame); none without a route
  // or targets.
  void Update(const Route* route, const Pose2& pose);

  int next() const { return next_; }  // index into Route::targets (-1: none)
  // kTrackedTargets x (x fwd, y left), m, ego frame of the last pose.
  const std::array<float, 2 * kTrackedTargets>& targets_ego() const { return targets_ego_; }

 private:
  double reached_m_;  // m
  int next_ = -1;
  std::array<float, 2 * kTrackedTargets> targets_ego_{};
};

}  // namespace sd
