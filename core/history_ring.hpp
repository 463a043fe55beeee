// HistoryRing<T>: the last `depth` per-tick snapshots of something (the BEV's actors and
// lights, the predicted planes), newest first: Push reuses the oldest slot, Back(k) is the
// snapshot k pushes before the newest, clamped to the oldest one held. Snapshots are reused
// in place (no allocation per tick once their buffers have grown).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sd {

template <class T>
class HistoryRing {
 public:
  // Keeps `depth` snapshots (>= 1); empties the ring.
  void Resize(std::size_t depth) {
    slots_.resize(std::max<std::size_t>(1, depth));
    Clear();
  }
  void Clear() {
    head_ = -1;
    count_ = 0;
  }
  bool empty() const { return count_ == 0; }
  int size() const { return count_; }  // snapshots held (<= depth)
  int depth() const { return static_cast<int>(slots_.size()); }

  // The slot of a new newest snapshot (the oldest one's, once full), to be overwritten.
  T& Push() {
    const int cap = depth();
    head_ = (head_ + 1) % cap;
    count_ = std::min(count_ + 1, cap);
    return slots_[static_cast<std::size_t>(head_)];
  }
  // The newest snapshot; the ring must not be empty.
  const T& Newest() const { return slots_[static_cast<std::size_t>(head_)]; }
  // The snapshot `back` pushes before the newest, clamped to [newest, oldest held]; null when empty.
  const T* Back(int back) const {
    if (count_ == 0) return nullptr;
    const int cap = depth();
    const int b = std::min(std::max(0, back), count_ - 1);
    return &slots_[static_cast<std::size_t>((head_ - b + cap) % cap)];
  }

 private:
  std::vector<T> slots_;
  int head_ = -1, count_ = 0;
};

}  // namespace sd
