// BevHistory: the predicted channels' memory, one snapshot per world tick in a ring of the
// BEV's history depth (BevSpec::history_depth, ticks): the dynamic classes' planes (BevSpec
// geometry, uint8) as predicted, the estimated pose (map frame, m / rad) they were predicted
// at, and whether the stop model said "affected by a red light".
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/history_ring.hpp"

namespace sd {

class BevHistory {
 public:
  struct Snapshot {
    std::int64_t tick = -1;
    Pose2 pose;                     // estimated pose the planes were predicted at
    std::vector<std::uint8_t> dyn;  // dynamic classes' planes, in the order Push was given
    bool stop = false;
  };

  // Keeps `depth` ticks.
  void Resize(std::size_t depth) { ring_.Resize(depth); }
  // Episode start: empty.
  void Clear() { ring_.Clear(); }
  bool empty() const { return ring_.empty(); }

  // The tick's snapshot: planes `classes` (indices into `bev`, planes of plane_size bytes).
  void Push(std::int64_t tick, const Pose2& pose, bool stop, const std::uint8_t* bev, const std::vector<int>& classes,
            std::size_t plane_size);
  // The snapshot `back` ticks before the newest, clamped to [newest, oldest kept]; null when empty.
  const Snapshot* Back(int back) const { return ring_.Back(back); }

 private:
  HistoryRing<Snapshot> ring_;
};

}  // namespace sd
