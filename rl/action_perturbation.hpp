// TriangularPerturbation: the data-collection noise of Codevilla et al. (2018): now and then,
// an offset on the steering or on the throttle/brake command that ramps linearly up to a
// random peak and back down over a short random window, after which the expert (the
// autopilot) is left alone to correct (a cooldown), so the data shows recoveries. Drawn from
// its own generator, seeded per episode. Actions are ROACH's (acc, steer), each in [-1, 1].
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "perception/dataset/dataset_frame.hpp"

namespace sd {

struct PerturbationConfig {
  bool enabled = true;
  double probability = 0.01;                    // per tick while idle: chance that a perturbation starts
  double steer_share = 0.7;                     // fraction of perturbations on the steering (the rest on acc)
  double steer_min = 0.1, steer_max = 0.4;      // |peak steer offset|
  double acc_min = 0.3, acc_max = 0.8;          // |peak acc offset|
  double duration_min = 0.5, duration_max = 2;  // s, the triangle's base
  double cooldown = 3.0;                        // s after one ends before the next may start
};

class TriangularPerturbation {
 public:
  explicit TriangularPerturbation(PerturbationConfig config = {}) : config_(config) {}
  void Reset(std::uint64_t seed);
  // The action to apply this tick (dt s long): `expert` plus the current offset, clamped.
  std::array<double, 2> Apply(const std::array<double, 2>& expert, double dt);
  // What the last Apply offset.
  PerturbationKind active() const { return active_; }

 private:
  PerturbationConfig config_;
  std::mt19937_64 rng_;
  PerturbationKind kind_ = PerturbationKind::None, active_ = PerturbationKind::None;
  int tick_ = 0, length_ = 0, cooldown_ = 0;
  double peak_ = 0;
};

}  // namespace sd
