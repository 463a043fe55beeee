// TriangularPerturbation: a steering window ramps linearly up to its peak and back down on one
// axis, the cooldown leaves the autopilot alone, and the draws are deterministic in the seed.
#include "rl/action_perturbation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sd {
namespace {

TEST(TriangularPerturbation, RampsUpAndDownOnOneAxisThenCoolsDown) {
  PerturbationConfig p;
  p.probability = 1.0;                    // start at once
  p.duration_min = p.duration_max = 0.9;  // 9 ticks
  p.steer_min = p.steer_max = 0.4;
  p.steer_share = 1.0;
  p.cooldown = 0.5;  // 5 ticks
  TriangularPerturbation t(p);
  t.Reset(3);
  std::vector<double> offsets;
  for (int i = 0; i < 9; ++i) {
    const auto a = t.Apply({0.2, 0.0}, 0.1);
    EXPECT_EQ(a[0], 0.2) << "acc untouched by a steering perturbation";
    EXPECT_EQ(t.active(), PerturbationKind::Steer);
    offsets.push_back(a[1]);
  }
  const double peak = std::abs(offsets[4]);
  EXPECT_NEAR(peak, 0.4, 1e-9) << "peak in the middle of the window";
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(offsets[i]), std::abs(offsets[i + 1])) << "ramps up";
  for (int i = 4; i < 8; ++i) EXPECT_GT(std::abs(offsets[i]), std::abs(offsets[i + 1])) << "ramps down";
  EXPECT_NEAR(std::abs(offsets[8]), 0.08, 1e-9) << "a fifth of the peak on the window's last tick";
  for (int i = 0; i < 5; ++i) {
    const auto a = t.Apply({0.2, 0.1}, 0.1);
    EXPECT_EQ(t.active(), PerturbationKind::None) << "cooldown: the autopilot corrects";
    EXPECT_EQ(a[1], 0.1);
  }
  t.Apply({0.2, 0.1}, 0.1);
  EXPECT_EQ(t.active(), PerturbationKind::Steer);
  // Deterministic in the seed.
  PerturbationConfig q;
  q.probability = 0.05;
  TriangularPerturbation x(q), y(q);
  x.Reset(7);
  y.Reset(7);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(x.Apply({0, 0}, 0.1), y.Apply({0, 0}, 0.1));
}

}  // namespace
}  // namespace sd
