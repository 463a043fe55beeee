#include "perception/bev_history.hpp"

#include <algorithm>
#include <cstring>

namespace sd {

void BevHistory::Push(std::int64_t tick, const Pose2& pose, bool stop, const std::uint8_t* bev,
                      const std::vector<int>& classes, std::size_t plane_size) {
  Snapshot& s = ring_.Push();
  s.tick = tick;
  s.pose = pose;
  s.stop = stop;
  const std::size_t P = plane_size;
  s.dyn.resize(classes.size() * P);
  for (std::size_t k = 0; k < classes.size(); ++k)
    std::memcpy(s.dyn.data() + k * P, bev + static_cast<std::size_t>(classes[k]) * P, P);
}

}  // namespace sd
