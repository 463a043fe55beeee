// Agent: whatever drives the ego in an evaluation episode: the rule-based autopilot or a
// trained policy. Act sees the env (its observation, and for privileged agents its world).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sd {

class DrivingEnv;

class Agent {
 public:
  virtual ~Agent() = default;
  virtual void Reset(std::uint64_t seed) = 0;
  // ROACH action (acc, steer), each in [-1, 1].
  virtual std::array<double, 2> Act(const DrivingEnv& env) = 0;
};

}  // namespace sd
