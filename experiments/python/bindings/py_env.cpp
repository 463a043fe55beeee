#include "bindings/py_env.hpp"

#include <cmath>

#include "bindings/config_overrides.hpp"
#include "core/config_error.hpp"
#include "experiments/route_set.hpp"

namespace sd::python {

PyEnv::PyEnv(const std::string& config_file, const std::string& overrides, const std::string& termination)
    : config_(LoadConfigWithOverrides(config_file, overrides)) {
  env_ = std::make_unique<DrivingEnv>(EnvConfigFor(config_, termination));
  routes_ = PlanRoutes(config_, env_->traffic());
  expert_ = std::make_unique<Autopilot>(config_.autopilot);
}

int PyEnv::RouteIndex(const std::string& id) const {
  std::string known;
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    if (routes_[i].name == id) return static_cast<int>(i);
    known += (i ? ", " : "") + routes_[i].name;
  }
  throw ConfigError(config_.file, "options.route", "no route '" + id + "' in this config", "pick one of: " + known);
}

void PyEnv::Reset(std::uint64_t seed, int route, double start_offset) {
  if (route < 0 || route >= static_cast<int>(routes_.size()))
    throw ConfigError(
        config_.file, "options.route",
        "route index " + std::to_string(route) + " out of range [0, " + std::to_string(routes_.size()) + ")",
        "pass a route id or an index below the number of routes");
  const Route& r = routes_[static_cast<std::size_t>(route)];
  if (start_offset >= 0) {
    if (!std::isfinite(start_offset) || start_offset >= r.length)
      throw ConfigError(config_.file, "options.start_offset",
                        "expected metres in [0, " + std::to_string(r.length) + "), got " + std::to_string(start_offset),
                        "the ego must start on the route");
    env_->Reset(seed, r, start_offset);
  } else {
    env_->Reset(seed, r);
  }
  expert_->Reset(seed);
  started_ = true;
}

StepResult PyEnv::Step(const std::array<double, 2>& action) {
  if (!started_) throw ConfigError("step()", "reset", "step called before reset", "call env.reset() first");
  for (double a : action)
    if (!std::isfinite(a))
      throw ConfigError("step()", "action", "expected finite (acc, steer) in [-1, 1], got a NaN or infinity",
                        "check the policy's output");
  return env_->Step(action);
}

std::array<double, 2> PyEnv::ExpertAction() {
  if (!started_) throw ConfigError("expert_action()", "reset", "called before reset", "call env.reset() first");
  return expert_->Act(*env_);
}

RouteScore PyEnv::Score() const {
  const EpisodeMonitor& m = env_->monitor();
  return ScoreRoute(m.all_events(), m.route_completion(), m.outside_fraction());
}

}  // namespace sd::python
