#include "perception/bev_history.hpp"

#include <algorithm>
#include <cstring>

namespace sd {

void BevHistory::Clear() {
  head_ = -1;
  count_ = 0;
}

void BevHistory::Push(std::int64_t tick, const Pose2& pose, bool stop, const std::uint8_t* bev,
                      const std::vector<int>& classes, std::size_t plane_size) {
  const int cap = static_cast<int>(ring_.size());
  head_ = (head_ + 1) % cap;
  count_ = std::min(count_ + 1, cap);
  Snapshot& s = ring_[static_cast<std::size_t>(head_)];
  s.tick = tick;
  s.pose = pose;
  s.stop = stop;
  const std::size_t P = plane_size;
  s.dyn.resize(classes.size() * P);
  for (std::size_t k = 0; k < classes.size(); ++k)
    std::memcpy(s.dyn.data() + k * P, bev + static_cast<std::size_t>(classes[k]) * P, P);
}

const BevHistory::Snapshot* BevHistory::Back(int back) const {
  if (count_ == 0) return nullptr;
  const int cap = static_cast<int>(ring_.size());
  const int b = std::min(std::max(0, back), count_ - 1);
  return &ring_[static_cast<std::size_t>((head_ - b + cap) % cap)];
}

}  // namespace sd
