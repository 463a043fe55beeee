#include "rl/action_perturbation.hpp"

#include <algorithm>
#include <cmath>

namespace sd {

void TriangularPerturbation::Reset(std::uint64_t seed) {
  rng_.seed(seed);
  kind_ = active_ = PerturbationKind::None;
  tick_ = length_ = cooldown_ = 0;
  peak_ = 0;
}

std::array<double, 2> TriangularPerturbation::Apply(const std::array<double, 2>& expert, double dt) {
  active_ = PerturbationKind::None;
  if (!config_.enabled) return expert;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (kind_ == PerturbationKind::None) {
    if (cooldown_ > 0) {
      --cooldown_;
      return expert;
    }
    if (u(rng_) >= config_.probability) return expert;
    const bool steer = u(rng_) < config_.steer_share;
    kind_ = steer ? PerturbationKind::Steer : PerturbationKind::Acc;
    const double lo = steer ? config_.steer_min : config_.acc_min, hi = steer ? config_.steer_max : config_.acc_max;
    peak_ = (lo + (hi - lo) * u(rng_)) * (u(rng_) < 0.5 ? -1.0 : 1.0);
    const double duration = config_.duration_min + (config_.duration_max - config_.duration_min) * u(rng_);
    length_ = std::max(1, static_cast<int>(std::lround(duration / dt)));
    tick_ = 0;
  }
  // Triangle over ticks 1..length of the window, zero just outside it at 0 and length + 1.
  ++tick_;
  const double phase = static_cast<double>(tick_) / (length_ + 1);
  const double offset = peak_ * (1.0 - std::abs(2.0 * phase - 1.0));
  std::array<double, 2> a = expert;
  const int axis = kind_ == PerturbationKind::Steer ? 1 : 0;
  a[axis] = std::clamp(a[axis] + offset, -1.0, 1.0);
  active_ = kind_;
  if (tick_ >= length_) {
    kind_ = PerturbationKind::None;
    cooldown_ = static_cast<int>(std::lround(config_.cooldown / dt));
  }
  return a;
}

}  // namespace sd
