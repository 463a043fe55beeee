// PyEnv: the C++ side of sumodrive.make(): one DrivingEnv on an experiment config (with the
// caller's overrides), its planned routes, and the autopilot that labels each state
// (expert_action, for imitation and DAgger). The Python Env wraps it; observations are the
// DrivingEnv's own buffers (rl/observation.hpp), written in place by each Reset/Step.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/metrics.hpp"
#include "experiments/experiment_config.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"

namespace sd::python {

class PyEnv {
 public:
  // ConfigError (file and key named) for a bad config, override or termination.
  PyEnv(const std::string& config_file, const std::string& overrides, const std::string& termination);

  const ExperimentConfig& config() const { return config_; }
  DrivingEnv& env() { return *env_; }
  const std::vector<Route>& routes() const { return routes_; }
  // Index of the route named `id`; ConfigError listing the ids when there is none.
  int RouteIndex(const std::string& id) const;

  // A new episode on routes()[route]; `start_offset` m into the route (< 0: the config's).
  void Reset(std::uint64_t seed, int route, double start_offset);
  // One tick with the ROACH action (acc, steer); ConfigError for a non-finite action or a
  // step before the first reset.
  StepResult Step(const std::array<double, 2>& action);
  // The autopilot's (acc, steer) in [-1, 1] for the current state.
  std::array<double, 2> ExpertAction();
  // The episode's score so far (DS, RC, IS and infraction counts, the leaderboard's formula).
  RouteScore Score() const;
  bool episode_started() const { return started_; }

 private:
  ExperimentConfig config_;
  std::unique_ptr<DrivingEnv> env_;
  std::vector<Route> routes_;
  std::unique_ptr<Autopilot> expert_;
  bool started_ = false;
};

}  // namespace sd::python
